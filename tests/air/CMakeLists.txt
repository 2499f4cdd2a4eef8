# SPDX-License-Identifier: MIT
ladle_test(air SOURCES test_bubbles.cpp test_air_model.cpp LIBS ladle_integrate ladle_geometry)
