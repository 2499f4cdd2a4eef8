# SPDX-License-Identifier: MIT
ladle_test(render SOURCES test_render.cpp LIBS PkgConfig::WEBPDEMUX)
