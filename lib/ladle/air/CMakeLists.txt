# SPDX-License-Identifier: MIT
# air: entrapped air with a pressure (the adiabatic bubble model): bubbles from the dry regions
# of voids/, their air carried between detections, and the force of their pressure on the metal.
ladle_module(air SOURCES bubbles.cpp air_model.cpp DEPS core io kernels voids)
