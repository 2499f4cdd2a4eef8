# SPDX-License-Identifier: MIT
# voids: the cavity on its dx/2 grid, the SPH colour function there, the wet/dry rule and the
# connected dry regions. One code for the solver's air model (air/) and ladle-post (analysis/).
ladle_module(voids SOURCES cavity_grid.cpp regions.cpp DEPS core io kernels)
