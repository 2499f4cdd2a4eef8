# SPDX-License-Identifier: MIT
foreach(tool ladle-mesh ladle-solve ladle-post ladle-bench ladle-mpi-pingpong)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
