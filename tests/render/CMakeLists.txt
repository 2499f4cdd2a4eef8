# SPDX-License-Identifier: MIT
# Under the sanitizers the leak check is off for these tests only: Mesa's llvmpipe keeps
# allocations from its JIT-compiled shaders until exit (frames in no module, so no suppression
# can name them). AddressSanitizer's other checks and UBSan still run on the render code.
if(LADLE_SANITIZE)
  ladle_test(render SOURCES test_render.cpp LIBS PkgConfig::WEBPDEMUX ENV_MODIFICATION "ASAN_OPTIONS=set:detect_leaks=0")
else()
  ladle_test(render SOURCES test_render.cpp LIBS PkgConfig::WEBPDEMUX)
endif()
