ladle_test(physics SOURCES test_physics.cpp test_particle_shifting.cpp)
# The rate loops as the step compiles them: on an AVX-512 machine that is the span pair loop of
# physics/span_pairs_avx512.hpp, which the tests must cover.
set_source_files_properties(test_physics.cpp PROPERTIES COMPILE_OPTIONS "${LADLE_STEP_OPTIONS}")
