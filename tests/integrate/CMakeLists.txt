ladle_test(integrate SOURCES test_threads.cpp LIBS ladle_validation)
