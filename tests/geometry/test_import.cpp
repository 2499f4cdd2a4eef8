// SPDX-License-Identifier: MIT
/// Mold import (ladle-mesh step 1): the same mesh from binary STL with a "solid" header,
/// ASCII STL and OBJ; one-line errors naming the file and the place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "ladle/core/error.hpp"
#include "ladle/geometry/mold_surface.hpp"
#include "test_support.hpp"

using namespace ladle;
using namespace ladle::geometry;

namespace {

const std::filesystem::path kWedge = std::filesystem::path(LADLE_REFDATA) / "meshes" / "cgt_wedge.stl";

/// Every triangle as its three corners, rotated so the smallest corner comes first, sorted.
std::vector<std::array<double, 9>> canonical(const TriangleSurface& s) {
  std::vector<std::array<double, 9>> out;
  for (const auto& t : s.triangles) {
    std::array<Vec3, 3> c{s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]};
    auto less = [](const Vec3& a, const Vec3& b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); };
    int first = int(std::min_element(c.begin(), c.end(), less) - c.begin());
    std::array<double, 9> row{};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) row[3 * k + a] = c[(first + k) % 3][a];
    out.push_back(row);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string error_of(const std::filesystem::path& p) {
  try {
    import_mold(p, 1e-3);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MoldImport, BinaryStlWithSolidHeaderAsciiStlAndObjGiveOneMesh) {
  {
    std::ifstream f(kWedge, std::ios::binary);
    char head[5];
    f.read(head, 5);
    ASSERT_EQ(std::string(head, 5), "solid") << "the reference file should start with 'solid'";
  }
  TriangleSurface binary = import_mold(kWedge, 1.0);
  ASSERT_EQ(binary.triangles.size(), 8u);
  EXPECT_EQ(binary.vertices.size(), 6u);  // a wedge: 6 corners after welding

  auto dir = test::temp_dir("import");
  std::vector<test::Triangle> tris;
  for (const auto& t : binary.triangles) tris.push_back({binary.vertices[t[0]], binary.vertices[t[1]], binary.vertices[t[2]]});
  test::write_ascii_stl(dir / "wedge.stl", tris);
  {
    std::ofstream obj(dir / "wedge.obj");
    obj.precision(17);
    obj << "# wedge\n";
    for (const Vec3& v : binary.vertices) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : binary.triangles) obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  TriangleSurface ascii = import_mold(dir / "wedge.stl", 1.0);
  TriangleSurface obj = import_mold(dir / "wedge.obj", 1.0);
  auto want = canonical(binary);
  auto a = canonical(ascii), o = canonical(obj);
  ASSERT_EQ(a.size(), want.size());
  ASSERT_EQ(o.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k)
    for (int q = 0; q < 9; ++q) {
      EXPECT_NEAR(a[k][q], want[k][q], 1e-9);
      EXPECT_NEAR(o[k][q], want[k][q], 1e-9);
    }
  // Scaling to metres.
  TriangleSurface metres = import_mold(kWedge, 1e-3);
  EXPECT_NEAR(metres.vertices[0].norm(), binary.vertices[0].norm() * 1e-3, 1e-12);
}

TEST(MoldImport, ErrorsNameTheFileAndThePlace) {
  auto dir = test::temp_dir("import_errors");
  { std::ofstream(dir / "empty.stl"); }
  EXPECT_NE(error_of(dir / "empty.stl").find("empty"), std::string::npos);
  EXPECT_NE(error_of(dir / "empty.stl").find("empty.stl"), std::string::npos);
  std::filesystem::create_directories(dir / "folder.stl");
  EXPECT_NE(error_of(dir / "folder.stl").find("directory"), std::string::npos);
  EXPECT_NE(error_of(dir / "missing.stl").find("does not exist"), std::string::npos);

  // Truncated binary STL: the wedge less its last 10 bytes.
  std::ifstream in(kWedge, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  {
    std::ofstream(dir / "cut.stl", std::ios::binary).write(bytes.data(), long(bytes.size() - 10));
  }
  std::string cut = error_of(dir / "cut.stl");
  EXPECT_NE(cut.find("truncated"), std::string::npos) << cut;
  EXPECT_NE(cut.find("8 triangles"), std::string::npos) << cut;

  // NaN in triangle 3 of a binary STL.
  std::string nan_bytes = bytes;
  float nan = std::nanf("");
  std::memcpy(nan_bytes.data() + 84 + 2 * 50 + 12 + 4, &nan, 4);
  { std::ofstream(dir / "nan.stl", std::ios::binary).write(nan_bytes.data(), long(nan_bytes.size())); }
  std::string bad = error_of(dir / "nan.stl");
  EXPECT_NE(bad.find("triangle 3"), std::string::npos) << bad;
  EXPECT_NE(bad.find("finite"), std::string::npos) << bad;

  // OBJ face index past the vertices, on line 5.
  { std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n"; }
  std::string obj = error_of(dir / "bad.obj");
  EXPECT_NE(obj.find("bad.obj: line 5"), std::string::npos) << obj;
  EXPECT_NE(obj.find("9"), std::string::npos) << obj;
}
