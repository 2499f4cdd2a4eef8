# SPDX-License-Identifier: MIT
add_executable(ladle-post main.cpp post_app.cpp)
target_link_libraries(ladle-post PRIVATE ladle_analysis ladle_render CLI11::CLI11)
