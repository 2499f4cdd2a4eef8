// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <filesystem>

#include "ladle/core/error.hpp"
#include "ladle/io/point_cloud.hpp"

using namespace ladle;

TEST(PointCloud, VtpRoundTrip) {
  auto dir = std::filesystem::temp_directory_path() / "ladle_test_vtp";
  std::filesystem::create_directories(dir);
  PointCloud c;
  c.points = {Vec3(0, 1, 2), Vec3(3, 4, 5)};
  c.add_field("kind", 1, true).values = {1, 2};
  c.add_field("velocity", 3).values = {0.5, 0, 0, 0, 0, -1.25};
  c.metadata["time"] = "0.25";
  write_vtp(dir / "p.vtp", c);
  PointCloud r = read_vtp(dir / "p.vtp");
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.points[1], Vec3(3, 4, 5));
  EXPECT_EQ(r.require("kind", 1, "p").values[1], 2);
  EXPECT_EQ(r.require("velocity", 3, "p").values[5], -1.25);
  EXPECT_EQ(r.metadata.at("time"), "0.25");
  EXPECT_FALSE(std::filesystem::exists(dir / "p.vtp.tmp"));
}

TEST(PointCloud, VtiRoundTripAndPvd) {
  auto dir = std::filesystem::temp_directory_path() / "ladle_test_vti";
  std::filesystem::create_directories(dir);
  ImageGrid g;
  g.origin = Vec3(-1, -2, 0);
  g.spacing = 0.5;
  g.cells = {3, 2, 1};
  auto& f = g.add_field("cavity", 1, true);
  f.values = {0, 1, 1, 0, 1, 0};
  write_vti(dir / "g.vti", g);
  ImageGrid r = read_vti(dir / "g.vti");
  EXPECT_EQ(r.cells, (std::array<int, 3>{3, 2, 1}));
  EXPECT_DOUBLE_EQ(r.spacing, 0.5);
  EXPECT_EQ(r.find("cavity")->values, f.values);
  write_pvd(dir / "s.pvd", {{0.0, "a.vtp"}, {0.5, "b.vtp"}});
  auto e = read_pvd(dir / "s.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[1].first, 0.5);
  EXPECT_EQ(e[1].second.filename(), "b.vtp");
}

TEST(PointCloud, MissingFileIsInputError) {
  EXPECT_THROW(read_vtp("/nonexistent/x.vtp"), InputError);
}
