# SPDX-License-Identifier: MIT
# One GoogleTest executable per module, mirroring lib/ladle/<module>.
# LADLE_REFDATA points at the repository's copy of the reference data (data/refdata, with its
# provenance); LADLE_SOURCE_DIR at the repo. Nothing outside the checkout is read.
set(LADLE_REFDATA "${CMAKE_SOURCE_DIR}/data/refdata")

function(ladle_test module)
  cmake_parse_arguments(T "" "ENV_MODIFICATION" "SOURCES;LIBS" ${ARGN})
  add_executable(test_${module} ${T_SOURCES})
  # A module's tests link that module (and what it names in LIBS): they see what it reaches.
  set(own)
  if(TARGET ladle_${module})
    set(own ladle_${module})
  endif()
  target_link_libraries(test_${module} PRIVATE ${own} ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${module} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
  target_compile_definitions(test_${module} PRIVATE
    LADLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LADLE_REFDATA="${LADLE_REFDATA}"
    LADLE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # One thread per test: ctest runs two tests at once on the 2-core machines.
  # ENV_MODIFICATION: one "VAR=set:value" for the module's tests (CMake's ENVIRONMENT_MODIFICATION).
  set(modification)
  if(T_ENV_MODIFICATION)
    set(modification ENVIRONMENT_MODIFICATION "${T_ENV_MODIFICATION}")
  endif()
  gtest_discover_tests(test_${module} PROPERTIES LABELS ${module} ENVIRONMENT OMP_NUM_THREADS=1 ${modification}
                       DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module core io kernels neighbors particles physics thermal voids air boundary inlet domain integrate geometry analysis render validation tools fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
