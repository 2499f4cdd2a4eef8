# SPDX-License-Identifier: MIT
ladle_test(geometry SOURCES test_import.cpp test_mesher.cpp LIBS ladle_geometry)
