# SPDX-License-Identifier: MIT
ladle_test(particles SOURCES test_particle_store.cpp)
