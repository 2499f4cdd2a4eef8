# SPDX-License-Identifier: MIT
# render: ladle-post's pictures by VTK's own renderer (headless under Xvfb), the animated fill
# (libwebp) and the ParaView state script. VTK's rendering, X11 and libwebp stay private here.
ladle_module(render
  SOURCES headless.cpp scene.cpp animation.cpp post_pictures.cpp paraview_state.cpp
  DEPS core io voids analysis
  PRIVATE_LIBS ${LADLE_RENDER_LIBRARIES})
if(TARGET ladle_render)
  vtk_module_autoinit(TARGETS ladle_render MODULES ${LADLE_RENDER_VTK_MODULES})
endif()
