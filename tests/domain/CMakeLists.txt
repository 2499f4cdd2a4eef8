ladle_test(domain SOURCES test_domain.cpp)
