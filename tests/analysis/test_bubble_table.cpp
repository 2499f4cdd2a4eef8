// SPDX-License-Identifier: MIT
// The solver's bubbles.csv as ladle-post reads it: snapshot rows kept, event rows skipped, a
// malformed line named; a pore gets the bubble whose centroid lies in it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ladle/analysis/bubble_table.hpp"
#include "ladle/core/error.hpp"

using namespace ladle;
using namespace ladle::analysis;
namespace fs = std::filesystem;

namespace {
fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("ladle_test_bubbles_" + name + std::to_string(::getpid()) + ".csv");
  std::ofstream(p) << text;
  return p;
}
constexpr const char* kHead = "# ladle_format_version 1\ntime_s,id,volume,pressure_Pa,air_mass_kg,x,y,z,event\n";
}  // namespace

TEST(BubbleTable, ReadsSnapshotRowsAndMatchesPores) {
  const fs::path p = write("good", std::string(kHead) +
                                       "0.05,1,0.002,101325,0.0024,0.01,0.02,0,closed\n"
                                       "0.1,1,0.0019,108000,0.0024,0.01,0.021,0,\n"
                                       "0.1,2,0.0001,101325,0.0001,-0.03,0.02,0,\n");
  const auto b = read_bubbles_csv(p);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].id, 1);
  EXPECT_DOUBLE_EQ(b[0].pressure, 108000);
  Region pore;
  pore.bbox_min = Vec3(0, 0, 0);
  pore.bbox_max = Vec3(0.02, 0.04, 0);
  pore.centroid = Vec3(0.01, 0.02, 0);
  const SolverBubble* m = bubble_of_pore(b, 0.1, pore);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->id, 1);
  EXPECT_EQ(bubble_of_pore(b, 0.2, pore), nullptr) << "no bubble at another time";
  EXPECT_TRUE(read_bubbles_csv(fs::temp_directory_path() / "ladle_no_such_bubbles.csv").empty());
  fs::remove(p);
}

TEST(BubbleTable, MalformedLinesNameTheLine) {
  const fs::path p = write("bad", std::string(kHead) + "0.1,1,0.0019,abc,0.0024,0.01,0.021,0,\n");
  try {
    read_bubbles_csv(p);
    FAIL() << "a word in a number column was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  const fs::path q = write("short", std::string(kHead) + "0.1,1,0.0019\n");
  EXPECT_THROW(read_bubbles_csv(q), InputError);
  fs::remove(p);
  fs::remove(q);
}

TEST(BubbleTable, LargestPerSnapshotFollowsAPoreThroughNewIds) {
  // The pore on the left (x < 0) vents and closes again as bubble 5; a small pocket beside it
  // and a larger bubble on the right are not it.
  std::vector<SolverBubble> b = {
      {0.1, 1, 2.0e-3, 101325, 2.4e-3, Vec3(-0.02, 0.02, 0)},  {0.1, 2, 1.0e-4, 101325, 1e-4, Vec3(-0.04, 0.02, 0)},
      {0.1, 3, 5.0e-3, 101325, 6e-3, Vec3(0.02, 0.02, 0)},     {0.2, 2, 1.0e-4, 101325, 1e-4, Vec3(-0.04, 0.02, 0)},
      {0.2, 5, 1.9e-3, 102000, 2.3e-3, Vec3(-0.02, 0.02, 0)},  {0.3, 3, 5.0e-3, 101325, 6e-3, Vec3(0.02, 0.02, 0)},
      {0.4, 5, 1.8e-3, 103000, 2.3e-3, Vec3(-0.021, 0.02, 0)},
  };
  const auto left = largest_per_snapshot(b, [](const SolverBubble& s) { return s.centroid.x() < 0; });
  ASSERT_EQ(left.size(), 3u) << "0.1, 0.2 and 0.4 s: none on the left at 0.3 s";
  EXPECT_EQ(left[0].id, 1);
  EXPECT_EQ(left[1].id, 5);
  EXPECT_DOUBLE_EQ(left[1].time, 0.2);
  EXPECT_EQ(left[2].id, 5);
  EXPECT_DOUBLE_EQ(left[2].time, 0.4);
  EXPECT_TRUE(largest_per_snapshot(b, [](const SolverBubble& s) { return s.volume > 1; }).empty());
}
