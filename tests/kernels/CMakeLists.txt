ladle_test(kernels SOURCES test_kernels.cpp)
