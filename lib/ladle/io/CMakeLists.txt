# SPDX-License-Identifier: MIT
# io: the TOML case file, VTK XML point and image files, state files.
ladle_module(io SOURCES case_config.cpp case_keys.cpp point_cloud.cpp state_file.cpp DEPS core
  PRIVATE_LIBS tomlplusplus::tomlplusplus ${LADLE_VTK_IO_LIBRARIES})
