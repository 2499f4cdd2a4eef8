// SPDX-License-Identifier: MIT
/// ladle-post end to end on a synthetic run written to disk: outputs, compare, bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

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
/// from below; `hole` leaves a 5 x 5 mm void in the fluid (an entrapped pore).
fs::path make_case(const fs::path& dir, bool hole, bool write_run = true, bool write_mesh = true) {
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
          if (hole && t >= 0.8 && x > 0.010 && x < 0.015 && y > 0.005 && y < 0.010) continue;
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
