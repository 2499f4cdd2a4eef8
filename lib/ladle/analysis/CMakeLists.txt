# SPDX-License-Identifier: MIT
# ladle/analysis: post-processing of solver snapshots (occupancy, pores, fill time, reports).
target_sources(ladle_core PRIVATE
  occupancy.cpp pores.cpp pore_tracker.cpp fill_time.cpp gate_velocity.cpp
  raster.cpp plot.cpp report.cpp run_analysis.cpp particle_picture.cpp)
