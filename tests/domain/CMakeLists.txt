ladle_test(domain SOURCES test_domain.cpp test_sound_speed.cpp)
