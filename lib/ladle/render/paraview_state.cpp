// SPDX-License-Identifier: MIT
#include "ladle/render/paraview_state.hpp"

#include <sstream>

#include "ladle/core/text.hpp"
#include "ladle/core/types.hpp"

namespace ladle::render {
namespace {

/// A Python string literal of `p` relative to the script's folder.
std::string relative(const ParaviewInputs& in, const std::filesystem::path& p) {
  const auto rel = std::filesystem::relative(p, in.script.parent_path()).generic_string();
  std::string out = "'";
  for (char c : rel) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + "'";
}

bool present(const std::filesystem::path& p) { return !p.empty() && std::filesystem::exists(p); }

}  // namespace

std::string paraview_state_script(const ParaviewInputs& in) {
  std::ostringstream o;
  o << "# ladle_format_version " << kFormatVersion << "\n"
    << "# The run of case '" << in.case_name << "' in ParaView, written by ladle-post:\n"
    << "#   paraview --script=open_in_paraview.py\n"
    << "#   LADLE_PARAVIEW_PNG=picture.png pvpython open_in_paraview.py   (a picture without the GUI)\n"
    << "import os\n"
    << "from paraview.simple import *\n\n"
    << "here = os.path.dirname(os.path.abspath(__file__))\n\n"
    << "def path(relative):\n    return os.path.normpath(os.path.join(here, relative))\n\n"
    << "view = GetActiveViewOrCreate('RenderView')\n"
    << "view.Background = [1, 1, 1]\n"
    << "view.OrientationAxesVisibility = 1\n\n";
  if (present(in.cavity_vti))
    o << "# The mold: the cavity's surface, translucent.\n"
      << "cavity = XMLImageDataReader(registrationName='cavity', FileName=[path(" << relative(in, in.cavity_vti) << ")])\n"
      << "cavity_points = CellDatatoPointData(registrationName='cavity points', Input=cavity)\n"
      << "mold = Contour(registrationName='mold surface', Input=cavity_points)\n"
      << "mold.ContourBy = ['POINTS', 'cavity']\n"
      << "mold.Isosurfaces = [0.5]\n"
      << "mold_display = Show(mold, view)\n"
      << "ColorBy(mold_display, None)\n"
      << "mold_display.DiffuseColor = [0.62, 0.64, 0.68]\n"
      << "mold_display.Opacity = " << (in.dimension == 3 ? "0.2" : "1.0") << "\n\n";
  if (present(in.particles_pvd))
    o << "# The metal: the solver's particles, coloured by speed.\n"
      << "particles = PVDReader(registrationName='particles', FileName=path(" << relative(in, in.particles_pvd) << "))\n"
      << "particles_display = Show(particles, view)\n"
      << "particles_display.SetRepresentationType('Point Gaussian')\n"
      << "particles_display.GaussianRadius = " << printf_string("%.6g", 0.5 * in.dx) << "  # m, dx/2\n"
      << "ColorBy(particles_display, ('POINTS', 'velocity', 'Magnitude'))\n"
      << "speed = GetColorTransferFunction('velocity')\n"
      << "speed.ApplyPreset('Viridis (matplotlib)', True)\n"
      << "particles_display.SetScalarBarVisibility(view, True)\n\n";
  if (present(in.occupancy_pvd))
    o << "# The metal's surface and the pores, from ladle-post's occupancy (hidden at first).\n"
      << "occupancy = PVDReader(registrationName='occupancy', FileName=path(" << relative(in, in.occupancy_pvd) << "))\n"
      << "occupancy_points = CellDatatoPointData(registrationName='occupancy points', Input=occupancy)\n"
      << "metal = Contour(registrationName='metal surface', Input=occupancy_points)\n"
      << "metal.ContourBy = ['POINTS', 'occupancy']\n"
      << "metal.Isosurfaces = [0.5]\n"
      << "metal_display = Show(metal, view)\n"
      << "ColorBy(metal_display, None)\n"
      << "metal_display.DiffuseColor = [0.26, 0.47, 0.82]\n"
      << "metal_display.Opacity = 0.5\n"
      << "Hide(metal, view)\n"
      << "pores = Threshold(registrationName='pores', Input=occupancy)\n"
      << "pores.Scalars = ['CELLS', 'pore_label']\n"
      << "pores.LowerThreshold = 1\n"
      << "pores.UpperThreshold = 1e9\n"
      << "pores_display = Show(pores, view)\n"
      << "ColorBy(pores_display, ('CELLS', 'pore_label'))\n"
      << "GetColorTransferFunction('pore_label').ApplyPreset('Reds', True)\n\n";
  if (present(in.fill_time_vti))
    o << "# The fill time (first time wet), hidden at first: show it with the eye in the pipeline browser.\n"
      << "fill_time = XMLImageDataReader(registrationName='fill time', FileName=[path(" << relative(in, in.fill_time_vti)
      << ")])\n"
      << "fill_time_display = Show(fill_time, view)\n"
      << "fill_time_display.SetRepresentationType('Slice')\n"
      << "ColorBy(fill_time_display, ('CELLS', 'fill_time'))\n"
      << "GetColorTransferFunction('fill_time').ApplyPreset('Viridis (matplotlib)', True)\n"
      << "Hide(fill_time, view)\n\n";
  o << "GetAnimationScene().UpdateAnimationUsingDataTimeSteps()\n"
    << "view.ResetCamera()\n";
  if (in.dimension == 2) o << "view.InteractionMode = '2D'\n";
  else o << "view.CameraPosition = [1, -1, 1]\nview.CameraViewUp = [0, 0, 1]\nview.ResetCamera()\n";
  o << "Render(view)\n"
    << "if os.environ.get('LADLE_PARAVIEW_PNG'):  # a batch picture: pvpython with this set\n"
    << "    SaveScreenshot(os.environ['LADLE_PARAVIEW_PNG'], view, ImageResolution=[1280, 960])\n";
  return o.str();
}

}  // namespace ladle::render
