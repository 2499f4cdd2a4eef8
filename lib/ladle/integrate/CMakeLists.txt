target_sources(ladle_core PRIVATE simulation.cpp run_output.cpp)
# The solver's step (simulation.cpp holds every per-particle loop) for the build machine's
# vector width (AVX2/AVX-512 where present). LADLE_NATIVE=OFF for a portable binary.
option(LADLE_NATIVE "Compile the solver's step for the build machine's CPU (-march=native)" ON)
if(LADLE_NATIVE)
  set_source_files_properties(simulation.cpp TARGET_DIRECTORY ladle_core PROPERTIES COMPILE_OPTIONS "-march=native")
endif()
