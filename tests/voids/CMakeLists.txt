# SPDX-License-Identifier: MIT
ladle_test(voids SOURCES test_regions.cpp)
