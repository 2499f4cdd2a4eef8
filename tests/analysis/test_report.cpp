// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ladle/analysis/raster.hpp"
#include "ladle/analysis/report.hpp"
#include "ladle/analysis/run_analysis.hpp"
#include "synthetic.hpp"

using namespace ladle;
using namespace ladle::analysis;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

/// A 2D box filling from below at 20 mm/s with a 5 x 5 mm void in the fluid from t = 0.8 s,
/// snapshots every 0.1 s to 0.1 `last` s.
RunAnalysis synthetic_run(const fs::path& snapshots, double inlet_speed = 0.3, int last = 20) {
  const Real dx = 1e-3;
  CaseConfig c = test::box_case_2d(snapshots.parent_path());
  c.name = "box-" + std::to_string(int(inlet_speed * 100));
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.04, 0.04, 0), dx / 2, 2);
  PostOptions o;
  o.progress = false;
  o.snapshot_dir = snapshots;
  RunAnalyzer an(c, m, o);
  for (int s = 1; s <= last; ++s) {
    const double t = 0.1 * s, level = std::min(0.04, 0.02 * t);
    Particles p;
    for (double y = 0.5 * dx; y < level; y += dx)
      for (double x = 0.5 * dx; x < 0.04; x += dx) {
        const bool hole = t >= 0.8 && x > 0.010 && x < 0.015 && y > 0.005 && y < 0.010;
        if (!hole) p.add(Vec3(x, y, 0), 1000 * dx * dx, 1000, y < 2.0 * dx && std::abs(x - 0.02) < 0.0055 ? Vec3(0, inlet_speed, 0) : Vec3::Zero());
      }
    an.add(t, p);
  }
  return an.finish();
}

}  // namespace

TEST(Raster, PngAndBase64) {
  Raster r(8, 4, {10, 20, 30});
  r.text(0, 0, "P1", {255, 0, 0}, 1);
  const auto png = encode_png(r);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  EXPECT_EQ(base64_encode({'M', 'a', 'n'}), "TWFu");
  EXPECT_EQ(base64_encode({'M', 'a'}), "TWE=");
  EXPECT_EQ(base64_encode({'M'}), "TQ==");
}

TEST(Report, RunProducesAllOutputs) {
  const fs::path dir = fs::path(testing::TempDir()) / "ladle_analysis_report" / "post";
  fs::remove_all(dir.parent_path());
  RunAnalysis r = synthetic_run(dir);
  // The void is one tracked pore, trapped at the end.
  ASSERT_EQ(r.trapped().size(), 1u);
  const auto* pore = r.trapped()[0];
  EXPECT_NEAR(pore->birth_time, 0.8, 1e-9);
  EXPECT_NEAR(pore->last().region.centroid.x(), 0.0125, 0.001);
  EXPECT_NEAR(pore->last().region.centroid.y(), 0.0075, 0.001);
  EXPECT_GT(pore->last().region.volume, 9e-6);
  EXPECT_LT(pore->last().region.volume, 30e-6);
  // Gate speed: the layers above the gate move at 0.3 m/s, under the 0.5 m/s critical velocity.
  ASSERT_EQ(r.gates.size(), 1u);
  EXPECT_NEAR(r.gates[0].max_speed(), 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(r.gate_excess(), 0.0);

  write_run_outputs(r, dir);
  for (const char* f : {"fill.csv", "gates.csv", "pores.csv", "pores.json", "fill_time.vti", "fill_time.png",
                        "report.html", "occupancy.pvd", "occupancy_000000.vti", "occupancy_000019.vti"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  auto j = nlohmann::json::parse(slurp(dir / "pores.json"));
  EXPECT_EQ(j["ladle_format_version"], kFormatVersion);
  EXPECT_EQ(j["pores"].size(), 1u);
  EXPECT_EQ(j["summary"]["trapped_pores"], 1);
  const std::string csv = slurp(dir / "fill.csv");
  EXPECT_EQ(csv.rfind("# ladle_format_version", 0), 0u);
  EXPECT_EQ(count(csv, "\n"), 22u);  // comment + header + 20 rows
  const auto occ = read_vti(dir / "occupancy_000019.vti");
  ASSERT_NE(occ.find("occupancy"), nullptr);
  ASSERT_NE(occ.find("pore_label"), nullptr);
  const auto ft = read_vti(dir / "fill_time.vti");
  ASSERT_NE(ft.find("fill_time"), nullptr);

  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("id=\"plot-fill\""), std::string::npos);
  EXPECT_NE(html.find("id=\"plot-pores\""), std::string::npos);
  EXPECT_NE(html.find("id=\"img-fill-time\""), std::string::npos);
  EXPECT_NE(html.find("id=\"table-pores\""), std::string::npos);
  EXPECT_GE(count(html, "src=\"data:image/png;base64,"), 3u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // no external resource
  const std::string summary = summary_table(r);
  EXPECT_NE(summary.find("trapped pores         1"), std::string::npos) << summary;
}

TEST(Report, CompareRanksByTrappedAir) {
  const fs::path base = fs::path(testing::TempDir()) / "ladle_analysis_compare";
  fs::remove_all(base);
  std::vector<RunAnalysis> runs;
  runs.push_back(synthetic_run(base / "a" / "post", 0.7));
  runs.push_back(synthetic_run(base / "b" / "post", 0.3));
  EXPECT_GT(runs[0].gate_excess(), 0.19);
  const Comparison c = compare_runs(runs, 0.0);
  EXPECT_DOUBLE_EQ(c.fill_fraction, runs[0].final_fill());  // both fill the box
  ASSERT_EQ(c.entries.size(), 2u);
  EXPECT_EQ(c.entries[0].run, 1u);  // same trapped air and fill time: less gate excess ranks first
  EXPECT_TRUE(c.warnings.empty());
  const std::string html = render_compare_html(runs, c);
  EXPECT_NE(html.find("id=\"table-ranking\""), std::string::npos);
  EXPECT_NE(html.find("id=\"plot-compare-fill\""), std::string::npos);
  EXPECT_NE(html.find("id=\"plot-compare-pores-fill\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"compare-warnings\""), std::string::npos);
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,"), 2u);
}

// A run stopped early holds little metal and so little air: it is compared with the others at
// the fraction it reached, not ranked first for its emptiness (issue 21).
TEST(Report, CompareRanksAtTheLastFillFractionEveryRunReaches) {
  const fs::path base = fs::path(testing::TempDir()) / "ladle_analysis_compare_early";
  fs::remove_all(base);
  std::vector<RunAnalysis> runs;
  runs.push_back(synthetic_run(base / "whole" / "post", 0.3));
  runs.push_back(synthetic_run(base / "stopped" / "post", 0.3, 7));  // 0.7 s: 35 % full, before the void
  runs[1].case_name = "stopped";
  runs[1].case_file = "stopped.toml";
  ASSERT_EQ(runs[0].trapped().size(), 1u);
  ASSERT_EQ(runs[1].trapped().size(), 0u);  // at its end it has no air: the old ranking put it first
  const Comparison c = compare_runs(runs, 0.0);
  EXPECT_NEAR(c.fill_fraction, 0.35, 0.02);
  EXPECT_FALSE(c.named);
  ASSERT_EQ(c.ranked(), 2u);
  EXPECT_EQ(c.entries[0].run, 0u) << "a tie at 35 %: the order given stays";
  for (const CompareEntry& e : c.entries) {
    EXPECT_NEAR(e.time, 0.7, 1e-9);
    EXPECT_EQ(e.pores, 0);
  }
  // At 60 % the whole run has its void and the stopped one is not ranked, with a word.
  const Comparison at = compare_runs(runs, 0.6);
  EXPECT_TRUE(at.named);
  ASSERT_EQ(at.ranked(), 1u);
  EXPECT_EQ(at.entries[0].run, 0u);
  EXPECT_EQ(at.entries[0].pores, 1);
  EXPECT_GT(at.entries[0].pore_volume, 9e-6);
  EXPECT_FALSE(at.entries[1].reaches);
  ASSERT_EQ(at.warnings.size(), 1u);
  EXPECT_NE(at.warnings[0].find("stopped.toml: never reaches fill fraction 0.6000"), std::string::npos) << at.warnings[0];
  const std::string csv = compare_csv(runs, at);
  EXPECT_NE(csv.find("\n1,box-30,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n,stopped,stopped.toml,"), std::string::npos) << csv;
  const std::string html = render_compare_html(runs, at);
  EXPECT_NE(html.find("id=\"compare-warnings\""), std::string::npos);
  EXPECT_NE(html.find("never reaches it"), std::string::npos);
}

// Hot metal (issue 20): a misrun makes scrap, so it ranks below any run without one; then a cold
// shut, a seam, ranks below entrapped air. Cold shuts count up to the compared snapshot.
TEST(Report, CompareRanksMisrunsThenColdShutsBeforeTheAir) {
  const fs::path base = fs::path(testing::TempDir()) / "ladle_analysis_compare_hot";
  fs::remove_all(base);
  std::vector<RunAnalysis> runs;
  for (const char* name : {"misrun", "cold", "warm"}) {
    runs.push_back(synthetic_run(base / name / "post", 0.3));
    runs.back().case_name = name;
    runs.back().hot_metal = true;
  }
  Misrun m;
  m.cells = 4;
  m.volume = 4 * runs[0].mask.cell_volume();
  runs[0].misruns.push_back(m);
  ColdShut early, late;
  early.cold = late.cold = true;
  early.time = 0.1;
  late.time = 1e3;  // after every snapshot: not counted at the fraction, counted at the end
  runs[1].meetings = {early, late};
  runs[2].meetings = {late};
  const Comparison c = compare_runs(runs, 0.0);
  ASSERT_EQ(c.ranked(), 3u);
  EXPECT_EQ(runs[c.entries[0].run].case_name, "warm");
  EXPECT_EQ(runs[c.entries[1].run].case_name, "cold");
  EXPECT_EQ(runs[c.entries[2].run].case_name, "misrun");
  EXPECT_EQ(c.entries[0].cold_shuts, 0);
  EXPECT_EQ(c.entries[1].cold_shuts, 1);
  EXPECT_EQ(c.entries[2].misruns, 1);
  const std::string csv = compare_csv(runs, c);
  EXPECT_NE(csv.find(",misruns,misrun_volume_si,cold_shuts,cold_shuts_at_fill\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0,0,1,0\n"), std::string::npos) << csv;  // warm: a cold shut only after the fraction
  EXPECT_NE(csv.find(",0,0,2,1\n"), std::string::npos) << csv;
  const std::string html = render_compare_html(runs, c);
  EXPECT_NE(html.find("<th>misruns at the end</th>"), std::string::npos);
  EXPECT_NE(html.find("<th>cold shuts there</th>"), std::string::npos);
}

TEST(Report, CompareSaysWhereRunsAreNotComparable) {
  const fs::path base = fs::path(testing::TempDir()) / "ladle_analysis_compare_unlike";
  fs::remove_all(base);
  std::vector<RunAnalysis> runs;
  runs.push_back(synthetic_run(base / "a" / "post"));
  runs.push_back(synthetic_run(base / "b" / "post"));
  runs.push_back(synthetic_run(base / "c" / "post"));
  runs[1].dx = 2 * runs[0].dx;
  runs[1].case_file = "coarse.toml";
  runs[2].mask.inside[runs[2].mask.inside.size() / 2] ^= 1;  // a cavity of another shape, at the same dx
  runs[2].mold_file = "other.stl";
  runs[2].case_file = "other.toml";
  const Comparison c = compare_runs(runs, 0.0);
  ASSERT_EQ(c.warnings.size(), 2u);
  EXPECT_NE(c.warnings[0].find("coarse.toml: dx 2 mm against 1 mm"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[1].find("other.toml: another cavity than box.toml (mold other.stl"), std::string::npos)
      << c.warnings[1];
  runs[2].mask = runs[0].mask;  // the same cavity from a file of another name: comparable
  EXPECT_EQ(compare_runs(runs, 0.0).warnings.size(), 1u);
  EXPECT_EQ(c.ranked(), 3u);  // still ranked, with the word
}

TEST(Report, HeadlessChromiumRendersTheReport) {
  const char* chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) GTEST_SKIP() << "no /usr/bin/chromium";
  const fs::path dir = fs::path(testing::TempDir()) / "ladle_analysis_chromium";
  fs::remove_all(dir);
  RunAnalysis r = synthetic_run(dir / "post");
  write_run_outputs(r, dir / "post");
  const fs::path html = fs::absolute(dir / "post" / "report.html");
  const std::string flags = std::string(chromium) +
                            " --headless --no-sandbox --disable-gpu --disable-background-networking"
                            " --disable-component-update --disable-sync --no-first-run --user-data-dir=" +
                            (dir / "profile").string();
  const std::string dom_cmd = flags + " --enable-logging=stderr --v=0 --dump-dom file://" + html.string() + " > " +
                              (dir / "dom.html").string() + " 2> " + (dir / "dom.err").string();
  ASSERT_EQ(std::system(dom_cmd.c_str()), 0) << slurp(dir / "dom.err");
  const std::string dom = slurp(dir / "dom.html");
  EXPECT_NE(dom.find("id=\"plot-fill\""), std::string::npos);
  EXPECT_NE(dom.find("id=\"plot-pores\""), std::string::npos);
  EXPECT_NE(dom.find("id=\"img-fill-time\""), std::string::npos);
  for (size_t k = 1; k <= r.pictures.size(); ++k)
    EXPECT_NE(dom.find("id=\"img-fill-" + std::to_string(k) + "\""), std::string::npos) << k;
  EXPECT_NE(dom.find("id=\"table-pores\""), std::string::npos);
  const std::string err = slurp(dir / "dom.err");
  EXPECT_EQ(err.find("Uncaught"), std::string::npos) << err;
  EXPECT_EQ(err.find("CONSOLE"), std::string::npos) << err;
  const fs::path shot = dir / "shot.png";
  const std::string shot_cmd = flags + " --window-size=1280,2400 --screenshot=" + shot.string() + " file://" +
                               html.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(shot_cmd.c_str()), 0);
  ASSERT_TRUE(fs::exists(shot));
  const std::string png = slurp(shot);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(Report, ThreeDimensionalRunRendersSlices) {
  const Real dx = 1e-3;
  CaseConfig c = test::box_case_2d("/nonexistent");
  c.dimension = 3;
  c.slice.reset();
  c.vents[0].min = Vec3(0, 0.0095, 0);
  c.vents[0].max = Vec3(0.01, 0.011, 0.01);
  c.gates[0].centre = Vec3(0.005, 0, 0.005);
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01), dx / 2, 3);
  PostOptions o;
  o.progress = false;
  RunAnalyzer an(c, m, o);
  for (int s = 1; s <= 4; ++s) {
    Particles p;
    const double level = 0.0025 * s;
    for (double z = 0.5 * dx; z < 0.01; z += dx)
      for (double y = 0.5 * dx; y < level; y += dx)
        for (double x = 0.5 * dx; x < 0.01; x += dx)
          if (!(s >= 3 && std::abs(x - 0.005) < 0.002 && std::abs(y - 0.004) < 0.002 && std::abs(z - 0.005) < 0.002))
            p.add(Vec3(x, y, z), 1000 * dx * dx * dx, 1000);
    an.add(0.1 * s, p);
  }
  RunAnalysis r = an.finish();
  ASSERT_EQ(r.trapped().size(), 1u);
  EXPECT_NEAR(r.trapped()[0]->last().region.centroid.z(), 0.005, 0.5e-3);
  EXPECT_GT(r.fill_time_picture.png.size(), 100u);
  const std::string html = render_report_html(r);
  EXPECT_NE(html.find("mid-plane slices"), std::string::npos);
  EXPECT_NE(summary_table(r).find("(x, y, z)"), std::string::npos);
}

// A vent with an area is an orifice (air/air_model.hpp, Eq. (A5)): the solver keeps the air at
// it as a bubble, so ladle-post counts it a pore; an open vent lets it escape.
TEST(Report, AirAtAnOrificeVentIsAPore) {
  const Real dx = 1e-3;
  for (double area : {0.0, 1e-3}) {
    CaseConfig c = test::box_case_2d("/nonexistent");
    c.vents[0].area = area;
    CavityMask m = box_cavity(Vec3(-dx, -dx, 0), Vec3(0.04 + dx, 0.04 + dx, 0), dx / 2, 2);
    for (int j = 0; j < m.cells[1]; ++j)  // a mold wall of one dx all round: the border is closed
      for (int i = 0; i < m.cells[0]; ++i)
        if (i < 2 || j < 2 || i >= m.cells[0] - 2 || j >= m.cells[1] - 2) m.inside[size_t(m.index(i, j, 0))] = 0;
    PostOptions o;
    o.progress = false;
    RunAnalyzer an(c, m, o);
    Particles p;
    for (double y = 0.5 * dx; y < 0.02; y += dx)
      for (double x = 0.5 * dx; x < 0.04; x += dx) p.add(Vec3(x, y, 0), 1000 * dx * dx, 1000);
    an.add(0.0, p);
    const RunAnalysis r = an.finish();
    ASSERT_EQ(r.fill.size(), 1u);
    EXPECT_EQ(r.fill[0].pores, area > 0 ? 1 : 0) << "vent area " << area;
    EXPECT_GT(area > 0 ? r.fill[0].pore_volume : r.fill[0].vented_volume, 3e-4);
  }
}
