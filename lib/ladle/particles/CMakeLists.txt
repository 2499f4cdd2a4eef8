# SPDX-License-Identifier: MIT
ladle_module(particles SOURCES particle_store.cpp DEPS core)
