# SPDX-License-Identifier: MIT
# voids: the cavity on its dx/2 grid, the SPH colour function there, the wet/dry rule and the
# connected dry regions. One code for the solver's air model (air/) and ladle-post (analysis/).
ladle_module(voids STEP_SOURCES cavity_grid.cpp regions.cpp DEPS core io kernels)
# With -march=native GCC would fuse a * b + c into one rounding (FMA): the colour, the regions and
# so the bubbles would then depend on the build machine. Without fusion they are the same to the
# bit as a portable build's, and ladle-post's pores stay those of the solver's air model.
set_property(SOURCE cavity_grid.cpp regions.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
