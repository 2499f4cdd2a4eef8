# SPDX-License-Identifier: MIT
# boundary: Type II ghost update and the wall guard.
ladle_module(boundary STEP_SOURCES wall_guard.cpp DEPS core neighbors particles physics)
