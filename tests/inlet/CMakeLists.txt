ladle_test(inlet SOURCES test_gate_inlet.cpp)
