// SPDX-License-Identifier: MIT
/// The rendered pictures (render/): stored pictures of synthetic scenes compared by a tolerant
/// image difference, the cameras' directions, the particles' drawn size, the animation, the
/// ParaView script (run against a stub of paraview.simple) and the headless display.
/// LADLE_WRITE_RENDER_REFERENCE=1 rewrites the stored pictures (tests/data/render/).
#include <gtest/gtest.h>
#include <webp/demux.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ladle/core/atomic_file.hpp"
#include "ladle/render/animation.hpp"
#include "ladle/render/headless.hpp"
#include "ladle/render/paraview_state.hpp"
#include "ladle/render/scene.hpp"

namespace fs = std::filesystem;
using namespace ladle;
using analysis::Raster;
using analysis::Rgb;

namespace {

const fs::path kStored = fs::path(LADLE_SOURCE_DIR) / "tests" / "data" / "render";

/// A box cavity of nx x ny x nz cells of 1 mm (3D; 2D: nz = 1) with a square pillar in its middle.
CavityMask box_mask(int nx, int ny, int nz) {
  CavityMask m;
  m.dimension = nz > 1 ? 3 : 2;
  m.spacing = 1e-3;
  m.cells = {nx, ny, nz};
  m.inside.assign(size_t(m.n_cells()), 1);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const bool border = i == 0 || j == 0 || i == nx - 1 || j == ny - 1 || (nz > 1 && (k == 0 || k == nz - 1));
        const bool pillar = std::abs(i - nx / 2) < 3 && std::abs(j - ny / 2) < 3;
        if (border || pillar) m.inside[size_t(m.index(i, j, k))] = 0;
      }
  return m;
}

/// Metal below the half height (z in 3D, y in 2D) with a ball-shaped pore in it at +2 kPa, and
/// vented air above.
render::FillScene pore_scene(const CavityMask& m) {
  render::FillScene s;
  s.wet.assign(size_t(m.n_cells()), 0);
  s.air.assign(size_t(m.n_cells()), render::kNoAir);
  const bool three_d = m.dimension == 3;
  const int up = three_d ? 2 : 1;
  const Vec3 pore(0.25 * m.cells[0], three_d ? 0.5 * m.cells[1] : 0.25 * m.cells[1], three_d ? 0.25 * m.cells[2] : 0.0);
  for (Index c = 0; c < m.n_cells(); ++c) {
    if (!m.inside[size_t(c)]) continue;
    const auto ijk = m.ijk(c);
    const Vec3 at(ijk[0] + 0.5, ijk[1] + 0.5, three_d ? ijk[2] + 0.5 : 0.0);
    if (ijk[size_t(up)] >= m.cells[size_t(up)] / 2) s.air[size_t(c)] = render::kVentedAir;
    else if ((at - pore).norm() < (three_d ? 4.0 : 5.0)) s.air[size_t(c)] = 1;
    else s.wet[size_t(c)] = 1;
  }
  s.pore_ids = {1};
  s.pore_gauge_pressure = {2000.0};
  s.labels = {{pore * 1e-3, "P1 +2 kPa"}};
  s.title = "synthetic";
  return s;
}

double non_white_share(const Raster& r) {
  size_t n = 0;
  for (int y = 0; y < r.height(); ++y)
    for (int x = 0; x < r.width(); ++x) {
      const Rgb c = r.get(x, y);
      n += (c.r < 235 || c.g < 235 || c.b < 235) ? 1 : 0;
    }
  return double(n) / (double(r.width()) * r.height());
}

/// The share of the pixels of [x0, x1) x [y0, y1) for which pred(colour) holds.
template <class Pred>
double share_where(const Raster& r, int x0, int x1, int y0, int y1, Pred pred) {
  size_t n = 0, all = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++all) n += pred(r.get(x, y)) ? 1 : 0;
  return all ? double(n) / double(all) : 0.0;
}

/// The share of pixels within `tol` of colour `c` inside the rectangle [x0, x1) x [y0, y1).
double share_of(const Raster& r, Rgb c, int tol, int x0, int x1, int y0, int y1) {
  return share_where(r, x0, x1, y0, y1, [&](Rgb p) {
    return std::abs(p.r - c.r) <= tol && std::abs(p.g - c.g) <= tol && std::abs(p.b - c.b) <= tol;
  });
}

/// The pore scene of `m` drawn isometric at width x height pixels.
Raster draw_pore_scene(const CavityMask& m, int width, int height) {
  render::Renderer r(m);
  render::Frame f;
  f.width = width;
  f.height = height;
  return r.fill(pore_scene(m), f);
}

/// Compares with the stored picture (or rewrites it). A broken camera, an empty picture or a
/// lost layer moves far more than 1.5 % of the pixels by more than 40 levels.
void expect_like_stored(const Raster& pic, const std::string& name) {
  const fs::path file = kStored / name;
  if (std::getenv("LADLE_WRITE_RENDER_REFERENCE")) {
    fs::create_directories(kStored);
    write_bytes_atomically(file, analysis::encode_png(pic));
    GTEST_SKIP() << "rewrote " << file;
  }
  ASSERT_TRUE(fs::exists(file)) << file << " (LADLE_WRITE_RENDER_REFERENCE=1 writes it)";
  const Raster stored = analysis::read_png(file.string());
  const double share = render::differing_share(pic, stored, 40);
  EXPECT_LT(share, 0.015) << name << ": " << 100 * share << " % of the pixels differ";
  if (share >= 0.015) write_bytes_atomically(fs::path(testing::TempDir()) / ("ladle_" + name), analysis::encode_png(pic));
}

/// One display for the suite, as ladle-post has one for its run.
class Render : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      display_ = new render::HeadlessDisplay();
    } catch (const render::RenderUnavailable& e) {
      why_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    delete display_;
    display_ = nullptr;
  }
  void SetUp() override {
    // scripts/setup installs xvfb: a missing display is a failure here, not a skip.
    if (!display_) GTEST_FAIL() << why_;
  }
  static render::HeadlessDisplay* display_;
  static std::string why_;
};
render::HeadlessDisplay* Render::display_ = nullptr;
std::string Render::why_;

}  // namespace

TEST_F(Render, FillPicture3DLooksLikeItsStoredPicture) {
  const Raster pic = draw_pore_scene(box_mask(40, 30, 20), 480, 360);
  ASSERT_EQ(pic.width(), 480);
  ASSERT_EQ(pic.height(), 360);
  EXPECT_GT(non_white_share(pic), 0.2);
  // The pore, red through the translucent blue metal: a picture that lost it differs from the
  // stored one by less than the tolerance (it is 1 % of the pixels), so it is looked for (above
  // the colour bar).
  EXPECT_GT(share_where(pic, 0, 480, 0, 300, [](Rgb p) { return p.r > p.g + 25 && p.r > p.b + 5; }), 0.006);
  expect_like_stored(pic, "fill_3d.png");
}

TEST_F(Render, FillPicture2DLooksLikeItsStoredPicture) {
  const Raster pic = draw_pore_scene(box_mask(60, 40, 1), 480, 320);
  EXPECT_GT(non_white_share(pic), 0.3);
  // The pore at +2 kPa of a +-2 kPa scale takes the scale's red end.
  EXPECT_GT(share_of(pic, Rgb{205, 20, 20}, 30, 0, 480, 0, 320), 0.005);
  expect_like_stored(pic, "fill_2d.png");
}

TEST_F(Render, ViewsLookAlongTheirAxes) {
  // Metal only where x and z are both below half: seen from the front (looking along +y, z up,
  // x to the right) it is the lower left; from the top (y up the picture) it is the left half.
  const CavityMask m = box_mask(40, 40, 40);
  render::FillScene s;
  s.wet.assign(size_t(m.n_cells()), 0);
  s.air.assign(size_t(m.n_cells()), render::kNoAir);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto ijk = m.ijk(c);
    if (m.inside[size_t(c)] && ijk[0] < 20 && ijk[2] < 20) s.wet[size_t(c)] = 1;
  }
  render::Renderer r(m);
  render::Frame f;
  f.width = f.height = 300;
  auto metal_share = [](const Raster& pic, int x0, int x1, int y0, int y1) {
    // the metal's blue, through the translucent mold
    return share_where(pic, x0, x1, y0, y1, [](Rgb p) { return p.b > p.r + 40; });
  };
  f.view = PictureView::Front;
  const Raster front = r.fill(s, f);
  EXPECT_GT(metal_share(front, 40, 140, 160, 260), 0.8) << "lower left";
  EXPECT_LT(metal_share(front, 160, 260, 40, 140), 0.05) << "upper right";
  EXPECT_LT(metal_share(front, 160, 260, 160, 260), 0.05) << "lower right";
  f.view = PictureView::Top;
  const Raster top = r.fill(s, f);
  EXPECT_GT(metal_share(top, 40, 140, 40, 260), 0.8) << "left half";
  EXPECT_LT(metal_share(top, 160, 260, 40, 260), 0.05) << "right half";
}

TEST_F(Render, ParticlesAreDiscsOfTheirSize) {
  // One particle of radius 4 mm in a 40 mm box: the camera fits the grid with a 12 % margin, so
  // 400 pixels span 44.8 mm and the disc covers pi (4 mm * 400 / 44.8)^2 pixels.
  const CavityMask m = box_mask(40, 40, 1);
  render::Renderer r(m);
  render::ParticleScene s;
  s.position = {Vec3(0.015, 0.030, 0.0)};  // off the pillar
  s.value = {1.0};
  s.low = 0.0;
  s.high = 1.0;
  s.radius = 0.004;
  render::Frame f;
  f.width = f.height = 400;
  const Raster pic = r.particles(s, f);
  const Rgb top = analysis::colour_map(1.0);
  const double expected = M_PI * std::pow(4.0 * 400 / 44.8, 2);
  const double drawn = share_of(pic, top, 12, 0, 400, 0, 340) * 400 * 340;  // above the colour bar
  EXPECT_NEAR(drawn, expected, 0.08 * expected);
}

TEST(WebpAnimation, HoldsEveryFrameInItsOrder) {
  render::WebpAnimation anim(64, 48, 100, 90.0f);
  const Rgb colours[] = {{200, 30, 30}, {30, 200, 30}, {30, 30, 200}};
  for (const Rgb& c : colours) anim.add(Raster(64, 48, c));
  EXPECT_THROW(anim.add(Raster(32, 48)), std::runtime_error);
  const std::vector<std::uint8_t> bytes = anim.finish();
  ASSERT_GT(bytes.size(), 20u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "RIFF");
  EXPECT_EQ(std::string(bytes.begin() + 8, bytes.begin() + 12), "WEBP");
  WebPData data{bytes.data(), bytes.size()};
  WebPAnimDecoderOptions options;
  ASSERT_TRUE(WebPAnimDecoderOptionsInit(&options));
  options.color_mode = MODE_RGBA;
  WebPAnimDecoder* dec = WebPAnimDecoderNew(&data, &options);
  ASSERT_NE(dec, nullptr);
  WebPAnimInfo info;
  ASSERT_TRUE(WebPAnimDecoderGetInfo(dec, &info));
  EXPECT_EQ(info.frame_count, 3u);
  EXPECT_EQ(info.canvas_width, 64u);
  int frame = 0;
  while (WebPAnimDecoderHasMoreFrames(dec)) {
    std::uint8_t* rgba = nullptr;
    int timestamp = 0;
    ASSERT_TRUE(WebPAnimDecoderGetNext(dec, &rgba, &timestamp));
    const std::uint8_t* mid = rgba + 4 * (24 * 64 + 32);
    EXPECT_NEAR(mid[0], colours[frame].r, 12) << frame;
    EXPECT_NEAR(mid[1], colours[frame].g, 12) << frame;
    EXPECT_NEAR(mid[2], colours[frame].b, 12) << frame;
    EXPECT_EQ(timestamp, frame < 2 ? 100 * (frame + 1) : 300 + 1500) << "the last frame is held 1.5 s";
    ++frame;
  }
  EXPECT_EQ(frame, 3);
  WebPAnimDecoderDelete(dec);
}

TEST(ParaviewState, RunsAgainstAStubAndOpensOnlyFilesThatExist) {
  const fs::path dir = fs::path(testing::TempDir()) / "ladle_paraview_state";
  fs::remove_all(dir);
  for (const char* d : {"out/run", "out/mesh", "out/post", "stub/paraview"}) fs::create_directories(dir / d);
  for (const char* f : {"out/run/particles.pvd", "out/mesh/cavity.vti", "out/post/fill_time.vti"})
    std::ofstream(dir / f) << "x";
  render::ParaviewInputs in;
  in.case_name = "it's a case";
  in.dimension = 3;
  in.script = dir / "out/post/open_in_paraview.py";
  in.particles_pvd = dir / "out/run/particles.pvd";
  in.cavity_vti = dir / "out/mesh/cavity.vti";
  in.fill_time_vti = dir / "out/post/fill_time.vti";
  in.occupancy_pvd = dir / "out/post/occupancy.pvd";  // not written: left out of the script
  const std::string script = render::paraview_state_script(in);
  std::ofstream(in.script) << script;
  EXPECT_EQ(script.find("occupancy"), std::string::npos);
  EXPECT_NE(script.find("ladle_format_version"), std::string::npos);
  // A stub paraview.simple: every name is a function returning a proxy that takes any
  // attribute; readers record the files they are given, which must exist.
  std::ofstream(dir / "stub/paraview/__init__.py") << "";
  std::ofstream(dir / "stub/paraview/simple.py") << R"(import os, sys
opened = []
class Proxy:
    def __init__(self, **kw):
        self.__dict__.update(kw)
        for key in ('FileName', 'FileNames'):
            names = kw.get(key)
            if names is not None:
                opened.extend(names if isinstance(names, list) else [names])
    def __getattr__(self, name):
        return lambda *a, **k: Proxy()
def _factory(name):
    return lambda *a, **kw: Proxy(**kw)
for _n in ('XMLImageDataReader', 'CellDatatoPointData', 'Contour', 'Show', 'Hide', 'ColorBy', 'PVDReader',
           'GetColorTransferFunction', 'Threshold', 'GetAnimationScene', 'Render', 'GetActiveViewOrCreate',
           'SaveScreenshot'):
    globals()[_n] = _factory(_n)
import atexit
@atexit.register
def _report():
    missing = [f for f in opened if not os.path.exists(f)]
    print('opened', len(opened), 'missing', missing)
    if missing: os._exit(3)
__all__ = [n for n in globals() if not n.startswith('_') and n not in ('os', 'sys', 'atexit')]
)";
  const std::string cmd = "PYTHONPATH=" + (dir / "stub").string() + " python3 " + in.script.string() + " > " +
                          (dir / "log.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream log(dir / "log.txt");
  std::stringstream text;
  text << log.rdbuf();
  ASSERT_EQ(rc, 0) << text.str();
  EXPECT_NE(text.str().find("opened 3 missing []"), std::string::npos) << text.str();
}

TEST(HeadlessDisplay, StartsXvfbWithoutADisplayAndRestoresTheEnvironment) {
  const char* before = std::getenv("DISPLAY");
  const std::string saved = before ? before : "";
  unsetenv("DISPLAY");
  {
    render::HeadlessDisplay d;
    EXPECT_TRUE(d.started_xvfb());
    ASSERT_NE(std::getenv("DISPLAY"), nullptr);
    EXPECT_EQ(std::string(std::getenv("DISPLAY")), d.name());
    // A second one finds the first's server and starts none.
    render::HeadlessDisplay again;
    EXPECT_FALSE(again.started_xvfb());
  }
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
  if (before) setenv("DISPLAY", saved.c_str(), 1);
}
