// SPDX-License-Identifier: MIT
#include "ladle/render/scene.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkImageMapper3D.h>
#include <vtkImageProperty.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkShortArray.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>

#include "ladle/core/text.hpp"

namespace ladle::render {
namespace {

using analysis::Raster;
using analysis::Rgb;

constexpr double kMold[3] = {0.62, 0.64, 0.68};
constexpr double kMetal[3] = {0.26, 0.47, 0.82};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A box of cells of the cavity grid: the whole grid, or a close-up's part of it.
struct CellBox {
  std::array<int, 3> lo{0, 0, 0}, n{1, 1, 1};
};

CellBox whole_grid(const CavityMask& m) { return {{0, 0, 0}, m.cells}; }

/// The cells that [lo, hi] (m) touches.
CellBox cells_of(const CavityMask& m, const Vec3& lo, const Vec3& hi) {
  CellBox b;
  const int axes = m.dimension == 3 ? 3 : 2;
  for (int a = 0; a < axes; ++a) {
    const int i0 = std::clamp(int(std::floor((lo[a] - m.origin[a]) / m.spacing)), 0, m.cells[size_t(a)] - 1);
    const int i1 = std::clamp(int(std::ceil((hi[a] - m.origin[a]) / m.spacing)), i0 + 1, m.cells[size_t(a)]);
    b.lo[size_t(a)] = i0;
    b.n[size_t(a)] = i1 - i0;
  }
  return b;
}

/// A point image over the box's cell centres, one layer of mold cells added around (3D), so
/// that iso-surfaces close at the box's border.
vtkSmartPointer<vtkImageData> padded_image(const CavityMask& m, const CellBox& b) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  const bool three_d = m.dimension == 3;
  const int pad = three_d ? 1 : 0;
  img->SetDimensions(b.n[0] + 2 * pad, b.n[1] + 2 * pad, three_d ? b.n[2] + 2 : 1);
  img->SetSpacing(m.spacing, m.spacing, m.spacing);
  img->SetOrigin(m.origin.x() + (b.lo[0] + 0.5 - pad) * m.spacing, m.origin.y() + (b.lo[1] + 0.5 - pad) * m.spacing,
                 three_d ? m.origin.z() + (b.lo[2] - 0.5) * m.spacing : 0.0);
  return img;
}

/// Calls f(point index in the padded image, cell index in the grid) for every cell of the box.
template <class F>
void for_box_cells(const CavityMask& m, const CellBox& b, F f) {
  const bool three_d = m.dimension == 3;
  const int pad = three_d ? 1 : 0;
  const vtkIdType nx = b.n[0] + 2 * pad, ny = b.n[1] + 2 * pad;
  for (int k = 0; k < b.n[2]; ++k)
    for (int j = 0; j < b.n[1]; ++j)
      for (int i = 0; i < b.n[0]; ++i)
        f((vtkIdType(k + pad) * ny + (j + pad)) * nx + (i + pad), m.index(b.lo[0] + i, b.lo[1] + j, b.lo[2] + k));
}

/// A float field of the padded image, `value(cell)` at the cells and 0 in the padding.
template <class F>
vtkSmartPointer<vtkImageData> float_image(const CavityMask& m, const CellBox& b, F value) {
  auto img = padded_image(m, b);
  vtkNew<vtkFloatArray> a;
  a->SetName("value");
  a->SetNumberOfTuples(img->GetNumberOfPoints());
  a->Fill(0.0);
  for_box_cells(m, b, [&](vtkIdType p, Index c) { a->SetValue(p, float(value(c))); });
  img->GetPointData()->SetScalars(a);
  return img;
}

/// A surface with its normals, first smoothed by a windowed sinc (so that the dx/2 cells do
/// not show as steps) where `smooth`.
vtkSmartPointer<vtkPolyData> finished_surface(vtkPolyData* surface, bool smooth, bool split_edges) {
  vtkNew<vtkWindowedSincPolyDataFilter> sinc;
  vtkNew<vtkPolyDataNormals> normals;
  if (smooth) {
    sinc->SetInputData(surface);
    sinc->SetNumberOfIterations(12);
    sinc->SetPassBand(0.1);
    sinc->NormalizeCoordinatesOn();
    normals->SetInputConnection(sinc->GetOutputPort());
  } else {
    normals->SetInputData(surface);
  }
  normals->SetSplitting(split_edges);
  normals->Update();
  return normals->GetOutput();
}

/// The 0.5 iso-surface of a 0/1 field, blurred by `blur_cells` first and smoothed after.
vtkSmartPointer<vtkPolyData> smooth_iso_surface(vtkImageData* field, double blur_cells, bool smooth_surface = true) {
  vtkSmartPointer<vtkImageData> input = field;
  vtkNew<vtkImageGaussianSmooth> blur;
  if (blur_cells > 0) {
    blur->SetInputData(field);
    blur->SetDimensionality(3);
    blur->SetStandardDeviations(blur_cells, blur_cells, blur_cells);
    blur->SetRadiusFactors(2.0, 2.0, 2.0);
    blur->Update();
    input = blur->GetOutput();
  }
  vtkNew<vtkFlyingEdges3D> iso;
  iso->SetInputData(input);
  iso->SetValue(0, 0.5);
  iso->ComputeNormalsOff();
  iso->Update();
  if (iso->GetOutput()->GetNumberOfPoints() == 0) return iso->GetOutput();  // no metal yet
  return finished_surface(iso->GetOutput(), smooth_surface, false);
}

/// A surface of one colour.
vtkSmartPointer<vtkActor> plain_actor(vtkPolyData* surface, const double (&colour)[3], double opacity, double specular) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetSpecular(specular);
  return actor;
}

/// A pore's gauge pressure: violet (suction) - gold (atmospheric) - red (compressed), so that
/// every pore stands out from the metal (blue), the vented air (white) and the mold (grey).
Rgb pressure_colour(double t) {  // t in [-1, 1]
  t = std::clamp(t, -1.0, 1.0);
  const double a = std::abs(t);
  const Rgb zero{250, 205, 40}, end = t >= 0 ? Rgb{205, 20, 20} : Rgb{125, 50, 215};
  auto mix = [&](std::uint8_t x, std::uint8_t y) { return std::uint8_t(std::lround(x + (y - x) * a)); };
  return {mix(zero.r, end.r), mix(zero.g, end.g), mix(zero.b, end.b)};
}

vtkSmartPointer<vtkLookupTable> table_of(Rgb (*colour)(double), double lo, double hi, double t0, double t1) {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(256);
  lut->SetTableRange(lo, hi);
  for (int i = 0; i < 256; ++i) {
    const Rgb c = colour(t0 + (t1 - t0) * i / 255.0);
    lut->SetTableValue(i, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
  }
  lut->SetNanColor(1, 1, 1, 1);
  lut->Build();
  return lut;
}

Rgb viridis(double t) { return analysis::colour_map(t); }

vtkSmartPointer<vtkScalarBarActor> colour_bar(vtkLookupTable* lut, const std::string& title, int width) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  bar->SetTitle(title.c_str());
  bar->SetOrientationToHorizontal();
  // Bottom right; a narrow picture (a tall 2D mold) gets a wider bar with fewer labels.
  const bool narrow = width < 800;
  bar->SetNumberOfLabels(narrow ? 3 : 5);
  bar->SetPosition(narrow ? 0.25 : 0.55, 0.02);
  bar->SetPosition2(narrow ? 0.72 : 0.42, 0.10);
  bar->SetUnconstrainedFontSize(true);
  bar->DrawBackgroundOn();  // legible over the metal
  bar->GetBackgroundProperty()->SetColor(1, 1, 1);
  bar->GetBackgroundProperty()->SetOpacity(0.85);
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(0.1, 0.1, 0.1);
    p->SetFontSize(16);
    p->ItalicOff();
    p->ShadowOff();
    p->BoldOff();
  }
  bar->SetLabelFormat("%.3g");
  return bar;
}

vtkSmartPointer<vtkTextActor> text_actor(const std::string& text, int size, double x, double y, bool boxed) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(text.c_str());
  t->SetDisplayPosition(int(x), int(y));
  vtkTextProperty* p = t->GetTextProperty();
  p->SetFontSize(size);
  p->SetColor(0.05, 0.05, 0.05);
  if (boxed) {
    p->SetBackgroundColor(1, 1, 1);
    p->SetBackgroundOpacity(0.75);
    p->BoldOn();
  }
  return t;
}

/// The screen's axes for a view: the direction from the focal point to the eye, and the up.
void view_axes(const Frame& f, bool two_d, Vec3* eye, Vec3* screen_up) {
  if (two_d) {
    *eye = Vec3::UnitZ();
    *screen_up = Vec3::UnitY();
    return;
  }
  const Vec3 up = f.up.norm() > 0 ? f.up.normalized() : Vec3::UnitZ();
  Vec3 front = Vec3(0, -1, 0) - up.dot(Vec3(0, -1, 0)) * up;  // towards the viewer of "front"
  if (front.norm() < 1e-6) front = Vec3::UnitZ() - up.dot(Vec3::UnitZ()) * up;
  front.normalize();
  const Vec3 right = up.cross(front);
  *screen_up = up;
  *eye = (front + right + up).normalized();  // isometric
  switch (f.view) {
    case PictureView::Isometric: break;  // as above
    case PictureView::Front: *eye = front; break;
    case PictureView::Back: *eye = -front; break;
    case PictureView::Right: *eye = right; break;
    case PictureView::Left: *eye = -right; break;
    case PictureView::Top: *eye = up, *screen_up = -front; break;
    case PictureView::Bottom: *eye = -up, *screen_up = -front; break;
  }
}

/// A parallel projection that fits the box [lo, hi] with a margin, seen along the frame's view.
void place_camera(vtkRenderer* r, const Frame& f, bool two_d, const Vec3& lo, const Vec3& hi) {
  Vec3 eye = Vec3::UnitZ(), up = Vec3::UnitY();
  view_axes(f, two_d, &eye, &up);
  const Vec3 centre = 0.5 * (lo + hi);
  const Vec3 right = up.cross(eye).normalized();
  double half_w = 0, half_h = 0, half_d = 0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
    const Vec3 d = p - centre;
    half_w = std::max(half_w, std::abs(d.dot(right)));
    half_h = std::max(half_h, std::abs(d.dot(up)));
    half_d = std::max(half_d, std::abs(d.dot(eye)));
  }
  const double aspect = double(f.width) / f.height;
  // A 12 % margin, and the picture's content moved down by 4 % of its height: the title's room.
  const double scale = 1.12 * std::max({half_h, half_w / aspect, 1e-9});
  vtkCamera* cam = r->GetActiveCamera();
  cam->ParallelProjectionOn();
  const double dist = 4 * std::max({half_d, half_w, half_h, 1e-6});
  const Vec3 focus = centre + 0.08 * scale * up;
  cam->SetFocalPoint(focus.x(), focus.y(), focus.z());
  const Vec3 pos = focus + dist * eye;
  cam->SetPosition(pos.x(), pos.y(), pos.z());
  cam->SetViewUp(up.x(), up.y(), up.z());
  cam->SetParallelScale(scale);
  cam->SetClippingRange(dist - 2 * half_d - 1e-3, dist + 2 * half_d + 1e-3);
}

Raster grab(vtkRenderWindow* w) {
  vtkNew<vtkWindowToImageFilter> g;
  g->SetInput(w);
  g->SetInputBufferTypeToRGB();
  g->ReadFrontBufferOff();
  g->Update();
  vtkImageData* img = g->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  Raster out(dims[0], dims[1]);
  const auto* px = static_cast<const unsigned char*>(img->GetScalarPointer());
  const size_t row = 3 * size_t(dims[0]);
  for (int y = 0; y < dims[1]; ++y)  // VTK's rows start at the bottom
    out.set_row(dims[1] - 1 - y, px + size_t(y) * row);
  return out;
}

}  // namespace

struct Renderer::Impl {
  CavityMask mask;
  /// One window per picture size: resizing a window re-creates its frame buffers, and the
  /// frames, close-ups and moments of a run alternate between three sizes.
  std::map<std::pair<int, int>, vtkSmartPointer<vtkRenderWindow>> windows;
  vtkSmartPointer<vtkPolyData> mold_surface;  // 3D, built once
  Vec3 lo, hi;                                // the cavity's box, m

  bool two_d() const { return mask.dimension == 2; }

  vtkSmartPointer<vtkRenderer> begin(const Frame& f) {
    auto r = vtkSmartPointer<vtkRenderer>::New();
    r->SetBackground(1, 1, 1);
    r->SetUseDepthPeeling(!two_d() && f.fine);  // the translucent 3D mold and metal
    r->SetMaximumNumberOfPeels(4);
    r->SetOcclusionRatio(0.0);
    auto& w = windows[{f.width, f.height}];
    if (!w) {
      w = vtkSmartPointer<vtkRenderWindow>::New();
      w->SetOffScreenRendering(1);
      w->SetMultiSamples(0);
      w->SetAlphaBitPlanes(1);
      w->SetSize(f.width, f.height);
    }
    w->AddRenderer(r);
    return r;
  }

  Raster finish(vtkRenderer* r, const Frame& f, const std::vector<Label>& labels, const std::string& title) {
    const Vec3 flo = f.has_focus ? f.focus_min : lo, fhi = f.has_focus ? f.focus_max : hi;
    place_camera(r, f, two_d(), flo, fhi);
    for (const Label& l : labels) {  // at the labelled point's place on the screen, kept inside it
      if (f.has_focus && ((l.at - flo).minCoeff() < 0 || (fhi - l.at).minCoeff() < 0)) continue;
      r->SetWorldPoint(l.at.x(), l.at.y(), l.at.z(), 1.0);
      r->WorldToDisplay();
      double d[3];
      r->GetDisplayPoint(d);
      if (d[0] < 0 || d[1] < 0 || d[0] > f.width || d[1] > f.height) continue;
      // Centred above the point (neighbours' labels overlap less, the pore's middle shows),
      // kept inside the picture.
      const double half = 4.3 * double(l.text.size());
      r->AddActor2D(text_actor(l.text, 15, std::clamp(d[0] - half, 2.0, std::max(2.0, f.width - 2 * half)),
                               std::clamp(d[1] + 12, 2.0, f.height - 22.0), true));
    }
    if (!title.empty()) r->AddActor2D(text_actor(title, 20, 12, f.height - 34, false));
    vtkRenderWindow* window = r->GetRenderWindow();  // begin()'s, of this size
    window->Render();
    Raster out = grab(window);
    window->RemoveRenderer(r);
    return out;
  }

  /// The box's cells as an image on the plane (2D), coloured cell by cell.
  template <class F>
  vtkSmartPointer<vtkImageActor> cell_image(const CellBox& b, F colour) const {
    auto img = padded_image(mask, b);
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(img->GetNumberOfPoints());
    for_box_cells(mask, b, [&](vtkIdType p, Index c) {
      const Rgb v = mask.inside[size_t(c)] ? colour(c) : Rgb{150, 150, 150};
      rgb->SetTypedComponent(p, 0, v.r);
      rgb->SetTypedComponent(p, 1, v.g);
      rgb->SetTypedComponent(p, 2, v.b);
    });
    img->GetPointData()->SetScalars(rgb);
    auto actor = vtkSmartPointer<vtkImageActor>::New();
    actor->GetMapper()->SetInputData(img);
    actor->InterpolateOn();
    return actor;
  }

  CellBox box_of(const Frame& f) const { return f.has_focus ? cells_of(mask, f.focus_min, f.focus_max) : whole_grid(mask); }

  vtkSmartPointer<vtkActor> mold_actor(double opacity) const { return plain_actor(mold_surface, kMold, opacity, 0.1); }
};

Renderer::Renderer(const CavityMask& mask) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.mask = mask;
  s.mask.distance.clear();
  s.lo = mask.origin;
  s.hi = mask.origin + mask.spacing * Vec3(mask.cells[0], mask.cells[1], mask.dimension == 3 ? mask.cells[2] : 0);
  if (mask.dimension == 2) s.lo.z() = s.hi.z() = 0;
  if (mask.dimension == 3)
    s.mold_surface =
        smooth_iso_surface(float_image(mask, whole_grid(mask), [&](Index c) { return mask.inside[size_t(c)] ? 1.0 : 0.0; }), 0.0);
}

Renderer::~Renderer() = default;

namespace {

/// The metal's surface, blue and half translucent so that the air inside it shows.
vtkSmartPointer<vtkActor> metal_actor(const CavityMask& m, const CellBox& box, const FillScene& scene, bool fine) {
  auto metal = smooth_iso_surface(float_image(m, box, [&](Index c) { return double(scene.wet[size_t(c)]); }), 0.8, fine);
  return plain_actor(metal, kMetal, 0.55, 0.3);
}

/// Every pore's and every below-resolution pocket's surface in one pass of discrete flying
/// edges, each point coloured by its region's `air_colour`; null where the box holds none.
template <class Colour>
vtkSmartPointer<vtkActor> air_actor(const CavityMask& m, const CellBox& box, const FillScene& scene, Colour air_colour) {
  constexpr short kPocket = 32001;  // the label of the below-resolution cells
  auto labels = padded_image(m, box);
  vtkNew<vtkShortArray> code;
  code->SetNumberOfTuples(labels->GetNumberOfPoints());
  code->Fill(0);
  bool any = false;
  for_box_cells(m, box, [&](vtkIdType p, Index c) {
    const int a = scene.air[size_t(c)];
    if (a > 0 || a == kBelowResolution) {
      code->SetValue(p, a > 0 ? short(std::min(a, 32000)) : kPocket);
      any = true;
    }
  });
  if (!any) return nullptr;
  labels->GetPointData()->SetScalars(code);
  vtkNew<vtkDiscreteFlyingEdges3D> iso;
  iso->SetInputData(labels);
  for (size_t v = 0; v < scene.pore_ids.size(); ++v) iso->SetValue(int(v), scene.pore_ids[v]);
  iso->SetValue(int(scene.pore_ids.size()), kPocket);
  iso->ComputeScalarsOn();
  iso->Update();
  vtkPolyData* surf = iso->GetOutput();
  vtkDataArray* lab = surf->GetPointData()->GetScalars();
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(surf->GetNumberOfPoints());
  for (vtkIdType p = 0; p < surf->GetNumberOfPoints(); ++p) {
    const int l = lab ? int(lab->GetTuple1(p)) : 0;
    const Rgb c = air_colour(l == kPocket ? kBelowResolution : l);
    rgb->SetTypedComponent(p, 0, c.r);
    rgb->SetTypedComponent(p, 1, c.g);
    rgb->SetTypedComponent(p, 2, c.b);
  }
  surf->GetPointData()->SetScalars(rgb);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(finished_surface(surf, true, true));
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

}  // namespace

Raster Renderer::fill(const FillScene& scene, const Frame& frame) {
  Impl& s = *impl_;
  // The pressure colours' range (pores beyond take the end colours), at least +-0.1 kPa.
  double pmax = 100.0;
  if (scene.pressure_scale > 0) pmax = std::max(pmax, scene.pressure_scale);
  else
    for (double p : scene.pore_gauge_pressure)
      if (std::isfinite(p)) pmax = std::max(pmax, std::abs(p));
  auto gauge_of = [&](int id) {
    for (size_t k = 0; k < scene.pore_ids.size(); ++k)
      if (scene.pore_ids[k] == id) return scene.pore_gauge_pressure[k];
    return kNaN;
  };
  auto air_colour = [&](int code) -> Rgb {
    if (code == kBelowResolution) return {240, 120, 0};
    const double p = gauge_of(code);
    return std::isfinite(p) ? pressure_colour(p / pmax) : Rgb{230, 40, 40};
  };
  auto r = s.begin(frame);
  const CellBox box = s.box_of(frame);
  if (s.two_d()) {
    r->AddActor(s.cell_image(box, [&](Index c) -> Rgb {
      if (scene.wet[size_t(c)]) return {66, 120, 209};
      const int a = scene.air[size_t(c)];
      return a > 0 || a == kBelowResolution ? air_colour(a) : Rgb{255, 255, 255};
    }));
  } else {
    r->AddActor(s.mold_actor(0.16));
    r->AddActor(metal_actor(s.mask, box, scene, frame.fine));
    if (auto air = air_actor(s.mask, box, scene, air_colour)) r->AddActor(air);
  }
  auto lut = table_of(pressure_colour, -pmax / 1e3, pmax / 1e3, -1.0, 1.0);
  if (!scene.pore_ids.empty() && !frame.has_focus) r->AddActor2D(colour_bar(lut, "pore air, kPa gauge", frame.width));
  return s.finish(r, frame, scene.labels, scene.title);
}

Raster Renderer::fill_time(const std::vector<double>& fill_time, const std::vector<Label>& labels,
                           const std::string& title, const Frame& frame) {
  Impl& s = *impl_;
  const CavityMask& m = s.mask;
  double t0 = 1e300, t1 = -1e300;
  for (Index c = 0; c < m.n_cells(); ++c)
    if (m.inside[size_t(c)] && std::isfinite(fill_time[size_t(c)]))
      t0 = std::min(t0, fill_time[size_t(c)]), t1 = std::max(t1, fill_time[size_t(c)]);
  if (!(t1 > t0)) t0 = 0, t1 = 1;
  auto lut = table_of(viridis, t0, t1, 0.0, 1.0);
  auto r = s.begin(frame);
  if (s.two_d()) {
    r->AddActor(s.cell_image(s.box_of(frame), [&](Index c) -> Rgb {
      const double t = fill_time[size_t(c)];
      return std::isfinite(t) ? viridis((t - t0) / (t1 - t0)) : Rgb{255, 255, 255};
    }));
  } else {
    // The cavity's surface, each point coloured by the fill time of the cavity cells around it.
    vtkNew<vtkPolyData> surf;
    surf->DeepCopy(s.mold_surface);
    vtkNew<vtkFloatArray> times;
    times->SetName("fill_time");
    times->SetNumberOfTuples(surf->GetNumberOfPoints());
    for (vtkIdType p = 0; p < surf->GetNumberOfPoints(); ++p) {
      double x[3];
      surf->GetPoint(p, x);
      double sum = 0;
      int n = 0;
      const int ci = int(std::floor((x[0] - m.origin.x()) / m.spacing - 0.5));
      const int cj = int(std::floor((x[1] - m.origin.y()) / m.spacing - 0.5));
      const int ck = int(std::floor((x[2] - m.origin.z()) / m.spacing - 0.5));
      for (int k = ck; k <= ck + 1; ++k)
        for (int j = cj; j <= cj + 1; ++j)
          for (int i = ci; i <= ci + 1; ++i) {
            if (i < 0 || j < 0 || k < 0 || i >= m.cells[0] || j >= m.cells[1] || k >= m.cells[2]) continue;
            const Index c = m.index(i, j, k);
            if (m.inside[size_t(c)] && std::isfinite(fill_time[size_t(c)])) sum += fill_time[size_t(c)], ++n;
          }
      times->SetValue(p, n ? float(sum / n) : float(kNaN));
    }
    surf->GetPointData()->SetScalars(times);
    vtkNew<vtkPolyDataMapper> sm;
    sm->SetInputData(surf);
    sm->SetLookupTable(lut);
    sm->UseLookupTableScalarRangeOn();
    vtkNew<vtkActor> sa;
    sa->SetMapper(sm);
    r->AddActor(sa);
  }
  r->AddActor2D(colour_bar(lut, "fill time, s", frame.width));
  return s.finish(r, frame, labels, title);
}

Raster Renderer::particles(const ParticleScene& scene, const Frame& frame) {
  Impl& s = *impl_;
  auto r = s.begin(frame);
  if (s.two_d()) r->AddActor(s.cell_image(s.box_of(frame), [](Index) { return Rgb{255, 255, 255}; }));
  else r->AddActor(s.mold_actor(0.14));
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> val;
  val->SetName("value");
  const double lift = s.two_d() ? 1e-3 * s.mask.spacing : 0.0;  // in front of the 2D mold image
  for (size_t i = 0; i < scene.position.size(); ++i) {
    pts->InsertNextPoint(scene.position[i].x(), scene.position[i].y(), scene.position[i].z() + lift);
    val->InsertNextValue(float(scene.value[i]));
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  cloud->GetPointData()->SetScalars(val);
  auto lut = table_of(viridis, scene.low, scene.high, 0.0, 1.0);
  lut->SetBelowRangeColor(lut->GetTableValue(0));
  lut->SetAboveRangeColor(lut->GetTableValue(255));
  vtkNew<vtkPointGaussianMapper> pm;
  pm->SetInputData(cloud);
  pm->SetScaleFactor(scene.radius);
  pm->SetTriangleScale(1.0);  // the splat shader draws a disc of radius ScaleFactor
  pm->SetLookupTable(lut);
  pm->UseLookupTableScalarRangeOn();
  pm->EmissiveOff();
  // A disc of the particle's size; in 3D shaded as a ball.
  pm->SetSplatShaderCode(s.two_d() ? "//VTK::Color::Impl\n"
                                     "float dist = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                                     "if (dist > 1.0) { discard; }\n"
                                   : "//VTK::Color::Impl\n"
                                     "float dist = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                                     "if (dist > 1.0) { discard; } else {\n"
                                     "  float scale = (1.0 - 0.6 * dist);\n"
                                     "  ambientColor *= scale; diffuseColor *= scale; }\n");
  vtkNew<vtkActor> pa;
  pa->SetMapper(pm);
  r->AddActor(pa);
  r->AddActor2D(colour_bar(lut, scene.value_name, frame.width));
  return s.finish(r, frame, {}, scene.title);
}

Frame cavity_frame(const CavityMask& mask, int side, const Vec3& up, PictureView view) {
  Frame f;
  f.up = up;
  f.view = view;
  if (mask.dimension == 3) {
    f.width = side;
    f.height = side * 3 / 4;
  } else {
    const double aspect = double(mask.cells[0]) / mask.cells[1];
    f.width = aspect >= 1 ? side : std::max(200, int(side * aspect));
    f.height = aspect >= 1 ? std::max(200, int(side / aspect)) : side;
  }
  f.width += f.width % 2;
  f.height += f.height % 2;
  return f;
}

double differing_share(const Raster& a, const Raster& b, int threshold) {
  if (a.width() != b.width() || a.height() != b.height()) return 1.0;
  const auto& pa = a.rgb();
  const auto& pb = b.rgb();
  size_t differ = 0;
  for (size_t p = 0; p + 2 < pa.size(); p += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(pa[p + size_t(c)]) - int(pb[p + size_t(c)])));
    differ += d > threshold ? 1 : 0;
  }
  return pa.empty() ? 0.0 : double(differ) / double(pa.size() / 3);
}

}  // namespace ladle::render
