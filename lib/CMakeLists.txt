# SPDX-License-Identifier: MIT
# One static (or header-only INTERFACE) library per module, ladle_<module>, declared in
# lib/ladle/<module>/CMakeLists.txt with the modules it may use (DEPS). The layering of
# docs/architecture.md is these DEPS: a module that needs another must say so here, and
# tests/tools/check_layering.py (a ctest) fails when a header or source includes a module
# its DEPS do not reach. CGAL and assimp stay PRIVATE to ladle_geometry, VTK to io, analysis and render:
# no header under lib/ladle names them.

# The solver's step (integrate/stepper.cpp, boundary/wall_guard.cpp, domain/domain.cpp, and the air
# model's air/air_model.cpp, voids/cavity_grid.cpp and voids/regions.cpp, whose colour and field
# sums run every detection):
# - -fno-math-errno: std::sqrt may then be a plain instruction. With errno semantics GCC keeps a
#   call for negative arguments, which is control flow it will not vectorise: the fused rate
#   loop's `omp simd` pair loop stayed scalar (nothing here reads errno).
# - -fno-trapping-math: lets GCC compute both sides of a select in a SIMD loop. Without it GCC
#   sinks a division into the side that uses it and then will not if-convert the loop, since
#   the division might trap: with AVX2 (no masked division) the pair loop stayed scalar, 1.5
#   times slower in 3D (issue 18, 2026-12-20). Nothing here unmasks floating-point traps.
# - -march=native for the build machine's vector width (AVX2/AVX-512 where present).
#   LADLE_NATIVE=OFF for a portable binary.
option(LADLE_NATIVE "Compile the solver's step for the build machine's CPU (-march=native)" ON)
set(ladle_step_options -fno-math-errno -fno-trapping-math)
if(LADLE_NATIVE)
  list(APPEND ladle_step_options -march=native)
endif()
# For the tests of the step's loops, which must run the code the step runs (tests/physics).
set(LADLE_STEP_OPTIONS "${ladle_step_options}" PARENT_SCOPE)

# ladle_module(NAME [SOURCES ...] [STEP_SOURCES ...] [DEPS module ...] [PRIVATE_LIBS ...])
# STEP_SOURCES are compiled with the step's options above.
function(ladle_module name)
  cmake_parse_arguments(M "" "" "SOURCES;STEP_SOURCES;DEPS;PRIVATE_LIBS" ${ARGN})
  set(target ladle_${name})
  if(M_SOURCES OR M_STEP_SOURCES)
    add_library(${target} STATIC ${M_SOURCES} ${M_STEP_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(Ladle::${name} ALIAS ${target})
  target_include_directories(${target} ${scope} ${PROJECT_SOURCE_DIR}/lib)
  set(deps)
  foreach(d IN LISTS M_DEPS)
    list(APPEND deps ladle_${d})
  endforeach()
  target_link_libraries(${target} ${scope} ladle_options ${deps})
  if(M_PRIVATE_LIBS)
    target_link_libraries(${target} PRIVATE ${M_PRIVATE_LIBS})
  endif()
  if(M_STEP_SOURCES)
    set_source_files_properties(${M_STEP_SOURCES} PROPERTIES COMPILE_OPTIONS "${ladle_step_options}")
  endif()
  # For the layering check: "module: dep dep ..."
  string(REPLACE ";" " " dep_words "${M_DEPS}")
  set_property(GLOBAL APPEND PROPERTY LADLE_MODULE_DEPS "${name}: ${dep_words}")
endfunction()

set(ladle_modules core io kernels neighbors particles physics thermal voids air boundary inlet domain integrate analysis render geometry)
if(LADLE_MPI)
  list(APPEND ladle_modules parallel)
else()
  # Not built, but its layering is still checked.
  set_property(GLOBAL APPEND PROPERTY LADLE_MODULE_DEPS "parallel: core io domain integrate")
endif()
foreach(module IN LISTS ladle_modules)
  add_subdirectory(ladle/${module})
endforeach()
get_property(module_deps GLOBAL PROPERTY LADLE_MODULE_DEPS)
string(REPLACE ";" "\n" module_deps "${module_deps}")
file(WRITE ${PROJECT_BINARY_DIR}/ladle_module_deps.txt "${module_deps}\n")
