# SPDX-License-Identifier: MIT
add_executable(ladle-mesh main.cpp mesh_app.cpp)
target_link_libraries(ladle-mesh PRIVATE ladle_geometry CLI11::CLI11)
