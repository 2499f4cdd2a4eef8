# SPDX-License-Identifier: MIT
# End-to-end checks of the three programs. bad_inputs: the corpus of tests/data/bad (one line on
# stderr, exit code 2, no half-written output for every broken input).
if(TARGET ladle-mesh AND TARGET ladle-solve AND TARGET ladle-post)
  add_test(NAME bad_inputs
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_inputs.py $<TARGET_FILE:ladle-mesh>
                   $<TARGET_FILE:ladle-solve> $<TARGET_FILE:ladle-post> ${CMAKE_SOURCE_DIR}/tests/data/bad)
  set_tests_properties(bad_inputs PROPERTIES LABELS tools TIMEOUT 120)
endif()
