// SPDX-License-Identifier: MIT
/// ladle-post end to end on a synthetic run written to disk: outputs, compare, bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ladle/analysis/raster.hpp"
#include "ladle/io/point_cloud.hpp"

namespace fs = std::filesystem;
using namespace ladle;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes case.toml, mesh/cavity.vti and run/particles*.vtp for a 2D 40 x 40 mm box filling
/// from below; `hole` leaves a hole_mm x hole_mm void in the fluid (an entrapped pore).
fs::path make_case(const fs::path& dir, bool hole, bool write_run = true, bool write_mesh = true, double hole_mm = 5) {
  fs::remove_all(dir);
  fs::create_directories(dir / "out" / "mesh");
  fs::create_directories(dir / "out" / "run");
  std::ofstream(dir / "case.toml") << R"([case]
name = ")" << dir.filename().string() << R"("
dimension = 2
output = "out"
[mold]
file = "mold.stl"
units = "mm"
slice_normal = "z"
slice_offset = 5
[particles]
dx = "1 mm"
[solver]
end_time = "2 s"
[post]
critical_gate_velocity = "0.5 m/s"
[[gate]]
name = "floor"
centre = [20, 0, 5]
normal = [0, 1, 0]
width = 10
length = 10
velocity = "0.3 m/s"
[[vent]]
name = "top"
min = [0, 40, 0]
max = [40, 42, 10]
)";
  const double dx = 1e-3;
  if (write_mesh) {
    ImageGrid g;
    g.spacing = dx / 2;
    g.origin = Vec3(-0.003, -0.003, -0.00025);
    g.cells = {92, 92, 1};
    g.add_field("cavity", 1, true);
    g.add_field("signed_distance", 1);
    auto& cav = g.fields[0];  // references after every add_field: the vector may move
    auto& sd = g.fields[1];
    for (int j = 0; j < 92; ++j)
      for (int i = 0; i < 92; ++i) {
        const Vec3 c = g.centre(i, j, 0);
        const double d = std::min({c.x(), 0.04 - c.x(), c.y(), 0.04 - c.y()});
        cav.values.push_back(d > 0 ? 1 : 0);
        sd.values.push_back(d);
      }
    write_vti(dir / "out" / "mesh" / "cavity.vti", g);
  }
  if (write_run) {
    std::vector<std::pair<double, std::string>> entries;
    for (int s = 0; s < 10; ++s) {
      const double t = 0.2 * (s + 1), level = std::min(0.04, 0.02 * t);
      PointCloud pc;
      pc.add_field("velocity", 3);
      pc.add_field("density", 1);
      pc.add_field("pressure", 1);
      pc.add_field("mass", 1);
      pc.add_field("kind", 1, true);
      pc.add_field("id", 1, true);
      auto& vel = pc.fields[0];
      auto& rho = pc.fields[1];
      auto& p = pc.fields[2];
      auto& m = pc.fields[3];
      auto& kind = pc.fields[4];
      auto& id = pc.fields[5];
      for (double y = 0.5 * dx; y < level; y += dx)
        for (double x = 0.5 * dx; x < 0.04; x += dx) {
          const double side = 1e-3 * hole_mm;
          if (hole && t >= 0.8 && x > 0.010 && x < 0.010 + side && y > 0.005 && y < 0.005 + side) continue;
          pc.points.emplace_back(x, y, 0);
          vel.values.insert(vel.values.end(), {0.0, 0.02, 0.0});
          rho.values.push_back(1000);
          p.values.push_back(0);
          m.values.push_back(1000 * dx * dx);
          kind.values.push_back(0);
          id.values.push_back(double(id.values.size()));
        }
      pc.metadata = {{"time", std::to_string(t)}, {"dimension", "2"}, {"dx", "0.001"}, {"h", "0.0013"}};
      char name[64];
      std::snprintf(name, sizeof name, "particles_%06d.vtp", s);
      write_vtp(dir / "out" / "run" / name, pc);
      entries.emplace_back(t, name);
    }
    write_pvd(dir / "out" / "run" / "particles.pvd", entries);
  }
  return dir / "case.toml";
}

struct Result {
  int code;
  std::string out, err;
};

Result run(const std::string& args, const fs::path& dir) {
#ifdef LADLE_POST_EXE
  const std::string cmd = std::string(LADLE_POST_EXE) + " " + args + " > " + (dir / "stdout.txt").string() + " 2> " +
                          (dir / "stderr.txt").string();
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(dir / "stdout.txt"), slurp(dir / "stderr.txt")};
#else
  (void)args, (void)dir;
  return {-1, "", ""};
#endif
}

}  // namespace

class PostCli : public testing::Test {
 protected:
  void SetUp() override {
#ifndef LADLE_POST_EXE
    GTEST_SKIP() << "ladle-post is not built";
#endif
    // One folder per test: ctest runs the tests of this suite as parallel processes, and a
    // shared stdout.txt / stderr.txt mixed one test's messages into another's.
    base = fs::path(testing::TempDir()) / "ladle_post_cli" /
           testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(base);
  }
  fs::path base;
};

TEST_F(PostCli, AnalysesARun) {
  const fs::path c = make_case(base / "holed", true);
  Result r = run(c.string(), base);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("trapped pores         1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("final fill fraction"), std::string::npos);
  const fs::path post = base / "holed" / "out" / "post";
  for (const char* f : {"report.html", "pores.json", "pores.csv", "fill.csv", "gates.csv", "fill_time.vti",
                        "fill_time.png", "occupancy.pvd", "occupancy_000009.vti"})
    EXPECT_TRUE(fs::exists(post / f)) << f;
  // No temporary left behind.
  for (const auto& e : fs::directory_iterator(post)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos);
}

TEST_F(PostCli, RendersPicturesAnAnimationCloseUpsAndAParaviewScript) {
  // An 8 mm pore: 64 mm2, over the close-ups' ten resolution volumes (10 x 4 mm2).
  const fs::path c = make_case(base / "rendered", true, true, true, 8);
  Result r = run(c.string() + " --pictures 2", base);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const fs::path post = base / "rendered" / "out" / "post";
  for (const char* f : {"pictures/fill.webp", "pictures/frames/frame_0000.png", "pictures/frames/frame_0009.png",
                        "pictures/fill_1.png", "pictures/fill_time.png", "pictures/particles_speed_t2.000.png",
                        "pictures/fill_t2.000.png",
                        "open_in_paraview.py"})
    EXPECT_TRUE(fs::exists(post / f)) << f;
  EXPECT_FALSE(fs::exists(post / "pictures/frames/frame_0010.png")) << "one frame per snapshot";
  const std::string html = slurp(post / "report.html");
  EXPECT_NE(html.find("id=\"img-animation\""), std::string::npos);
  EXPECT_NE(html.find("paraview --script=" + fs::absolute(post / "open_in_paraview.py").lexically_normal().string()),
            std::string::npos);
  // The pore table links the trapped pore's close-up, which exists.
  const auto at = html.find("href=\"pictures/pore_");
  ASSERT_NE(at, std::string::npos) << "no close-up link";
  const std::string link = html.substr(at + 6, html.find('"', at + 6) - at - 6);
  EXPECT_TRUE(fs::exists(post / link)) << link;
  EXPECT_NE(html.find("Pictures rendered by VTK"), std::string::npos);
  // The 2D speed picture draws discs over the mold: far more than a few dots of colour.
  const analysis::Raster speed = analysis::read_png((post / "pictures/particles_speed_t2.000.png").string());
  EXPECT_GE(speed.width(), 1000);
}

TEST_F(PostCli, ReportShowsEveryPictureInChromiumAtDesktopAndPhoneWidth) {
  const char* chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) GTEST_SKIP() << "no /usr/bin/chromium";
  const fs::path c = make_case(base / "browsed", true, true, true, 8);
  ASSERT_EQ(run(c.string(), base).code, 0);
  const fs::path post = fs::absolute(base / "browsed" / "out" / "post");
  for (int width : {1200, 390}) {
    // A page that frames the report at the width and writes, once it has loaded, how many of
    // its pictures (the animation and the data-URI ones) decoded, and how far it overflows.
    const fs::path page = post / ("check_" + std::to_string(width) + ".html");
    std::ofstream(page) << "<!DOCTYPE html><html><body><script>\n"
                           "const f = document.createElement('iframe');\n"
                           "f.style.width = '" << width << "px'; f.style.height = '900px'; f.src = 'report.html';\n"
                           "f.onload = () => setTimeout(() => {\n"
                           "  const d = f.contentDocument, imgs = [...d.images];\n"
                           "  const broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.id);\n"
                           "  const over = Math.max(0, d.documentElement.scrollWidth - f.contentWindow.innerWidth);\n"
                           "  const wide = [...d.body.querySelectorAll('*')].filter(e => e.getBoundingClientRect().right > "
                           "f.contentWindow.innerWidth + 1).map(e => e.tagName + '#' + e.id).slice(0, 5);\n"
                           "  document.body.setAttribute('data-result', 'images=' + imgs.length + ' broken=[' + broken + '] "
                           "overflow=' + over + ' wide=' + wide);\n"
                           "}, 300);\n"
                           "document.body.appendChild(f);\n</script></body></html>\n";
    const std::string cmd = std::string(chromium) +
                            " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-sync"
                            " --no-first-run --allow-file-access-from-files --virtual-time-budget=5000 --user-data-dir=" +
                            (base / "profile").string() + " --dump-dom file://" + page.string() + " > " +
                            (base / "dom.html").string() + " 2> /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string dom = slurp(base / "dom.html");
    const auto at = dom.find("data-result=\"");
    ASSERT_NE(at, std::string::npos) << width << ": " << dom.substr(0, 400);
    const std::string result = dom.substr(at + 13, dom.find('"', at + 13) - at - 13);
    EXPECT_NE(result.find("broken=[]"), std::string::npos) << width << ": " << result;
    EXPECT_NE(result.find("overflow=0"), std::string::npos) << width << ": " << result;
    EXPECT_EQ(result.find("images=0 "), std::string::npos) << result;
  }
}

TEST_F(PostCli, NoPicturesKeepsThePlainOnesAndNeedsNoDisplay) {
  const fs::path c = make_case(base / "plain", true);
  Result r = run(c.string() + " --no-pictures", base);
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path post = base / "plain" / "out" / "post";
  EXPECT_FALSE(fs::exists(post / "pictures" / "fill.webp"));
  const std::string html = slurp(post / "report.html");
  EXPECT_NE(html.find("id=\"img-fill-1\""), std::string::npos);
  EXPECT_NE(html.find("turned off (--no-pictures)"), std::string::npos);
  EXPECT_EQ(html.find("img-animation"), std::string::npos);
  EXPECT_TRUE(fs::exists(post / "open_in_paraview.py"));
}

TEST_F(PostCli, ComparesRuns) {
  const fs::path a = make_case(base / "with-pore", true);
  const fs::path b = make_case(base / "clean", false);
  Result r = run("--compare " + a.string() + " " + b.string() + " --output " + (base / "cmp").string(), base);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(base / "cmp" / "compare.html"));
  EXPECT_TRUE(fs::exists(base / "cmp" / "compare.csv"));
  const std::string csv = slurp(base / "cmp" / "compare.csv");
  EXPECT_NE(csv.find("\n1,clean,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,with-pore,"), std::string::npos) << csv;
  EXPECT_NE(r.out.find("2 of 2 runs ranked at fill fraction"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(the last that every run reaches)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not comparable"), std::string::npos) << r.out;  // the same cavity in two files
  // The clean run fills the box; the one with the pore ends at 98.5 %: at 99 % it is not ranked, and said so.
  r = run("--compare " + a.string() + " " + b.string() + " --at-fill 0.99 --output " + (base / "cmp").string(), base);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("1 of 2 runs ranked at fill fraction 0.9900 (--at-fill)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not comparable: " + a.string() + ": never reaches fill fraction 0.9900"), std::string::npos)
      << r.out;
}

TEST_F(PostCli, AtFillOutsideTheUnitIntervalOrWithoutCompareIsAnInputError) {
  const fs::path a = make_case(base / "a", false);
  const fs::path b = make_case(base / "b", false);
  for (const std::string& args : {"--compare " + a.string() + " " + b.string() + " --at-fill 1.5 --output " + (base / "c").string(),
                                 "--compare " + a.string() + " " + b.string() + " --at-fill 0 --output " + (base / "c").string(),
                                 a.string() + " --at-fill 0.5"}) {
    Result r = run(args, base);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find("--at-fill"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(base / "c")) << "nothing written for a refused option";
}

TEST_F(PostCli, MissingRunIsAnInputError) {
  const fs::path c = make_case(base / "norun", false, false);
  Result r = run(c.string(), base);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("ladle-post: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("particles.pvd"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST_F(PostCli, MissingCavityIsAnInputError) {
  const fs::path c = make_case(base / "nomesh", false, true, false);
  Result r = run(c.string(), base);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cavity.vti"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST_F(PostCli, MissingCaseFileIsAnInputError) {
  Result r = run((base / "nope.toml").string(), base);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("ladle-post: error: ", 0), 0u) << r.err;
}

TEST_F(PostCli, UsageErrorsAreOneLine) {
  for (const std::string args : {"", "--compare only-one.toml", "--no-such-option x.toml"}) {
    Result r = run(args, base);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err.rfind("ladle-post: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}
