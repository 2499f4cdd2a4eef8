# SPDX-License-Identifier: MIT
# air: entrapped air with a pressure (the adiabatic bubble model): bubbles from the dry regions
# of voids/, their air carried between detections, and the force of their pressure on the metal.
ladle_module(air SOURCES bubbles.cpp STEP_SOURCES air_model.cpp DEPS core io kernels voids)
# No fused multiply-adds under -march=native, as in voids/: the bubbles' fields and volumes stay
# the same to the bit on every machine.
set_property(SOURCE air_model.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
