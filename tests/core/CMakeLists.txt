ladle_test(core SOURCES test_thread_partition.cpp)
