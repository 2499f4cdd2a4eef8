# SPDX-License-Identifier: MIT
ladle_module(neighbors SOURCES cell_grid.cpp DEPS core)
