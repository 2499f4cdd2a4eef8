# SPDX-License-Identifier: MIT
# End-to-end checks of the three programs. bad_inputs: the corpus of tests/data/bad (one line on
# stderr, exit code 2, no half-written output for every broken input).
if(TARGET ladle-mesh AND TARGET ladle-solve AND TARGET ladle-post)
  add_test(NAME bad_inputs
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_inputs.py $<TARGET_FILE:ladle-mesh>
                   $<TARGET_FILE:ladle-solve> $<TARGET_FILE:ladle-post> ${CMAKE_SOURCE_DIR}/tests/data/bad)
  set_tests_properties(bad_inputs PROPERTIES LABELS tools TIMEOUT 120)
endif()
# resume_after_kill: a fill killed with SIGKILL and resumed repeats the uninterrupted run bit for bit.
if(TARGET ladle-mesh AND TARGET ladle-solve)
  add_test(NAME resume_after_kill
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.py $<TARGET_FILE:ladle-mesh>
                   $<TARGET_FILE:ladle-solve> ${CMAKE_SOURCE_DIR})
  set_tests_properties(resume_after_kill PROPERTIES LABELS tools TIMEOUT 300)
endif()
# precision_warning: ladle-solve warns that pair_precision = "mixed" has not passed its gate (issue 18).
if(TARGET ladle-mesh AND TARGET ladle-solve)
  add_test(NAME precision_warning
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_precision_warning.py $<TARGET_FILE:ladle-mesh>
                   $<TARGET_FILE:ladle-solve> ${CMAKE_SOURCE_DIR})
  set_tests_properties(precision_warning PROPERTIES LABELS tools TIMEOUT 120)
endif()
# layering: includes between modules follow each module's DEPS (lib/CMakeLists.txt).
add_test(NAME layering
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${CMAKE_SOURCE_DIR}/lib
                 ${CMAKE_BINARY_DIR}/ladle_module_deps.txt)
set_tests_properties(layering PROPERTIES LABELS layering TIMEOUT 60)
# mpi_agreement (-DLADLE_MPI=ON): 1, 2 and 4 ranks agree with the plain run; failures reach every rank.
if(LADLE_MPI AND TARGET ladle-mesh AND TARGET ladle-solve)
  add_executable(snapshot_diff snapshot_diff.cpp)
  target_link_libraries(snapshot_diff PRIVATE ladle_io)
  add_test(NAME mpi_agreement
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi.py $<TARGET_FILE:ladle-mesh>
                   $<TARGET_FILE:ladle-solve> $<TARGET_FILE:snapshot_diff> ${LADLE_MPIEXEC} ${CMAKE_SOURCE_DIR})
  set_tests_properties(mpi_agreement PROPERTIES LABELS "tools;mpi" TIMEOUT 900)
endif()
# resume_after_kill_2_ranks: the same on 2 MPI ranks, each writing its part of the checkpoint.
if(LADLE_MPI AND TARGET ladle-mesh AND TARGET ladle-solve)
  add_test(NAME resume_after_kill_2_ranks
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.py $<TARGET_FILE:ladle-mesh>
                   $<TARGET_FILE:ladle-solve> ${CMAKE_SOURCE_DIR} --ranks 2 ${LADLE_MPIEXEC})
  set_tests_properties(resume_after_kill_2_ranks PROPERTIES LABELS "tools;mpi" TIMEOUT 600)
endif()
# validation_compare: the figure-by-figure gate of scripts/validation_compare.py (issue 18).
add_test(NAME validation_compare
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_validation_compare.py
                 ${CMAKE_SOURCE_DIR}/scripts/validation_compare.py)
set_tests_properties(validation_compare PROPERTIES LABELS tools TIMEOUT 60)
