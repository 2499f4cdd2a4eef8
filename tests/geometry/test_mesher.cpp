// SPDX-License-Identifier: MIT
/// build_mesh against exact counts (cube), the seed paper's Fig. 2 projective rule (line and
/// central symmetry), every detecting point inside the cavity on the seed mold and the
/// reference meshes, and the refusals and repairs of bad molds.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "ladle/core/error.hpp"
#include "ladle/geometry/mesher.hpp"
#include "ladle/geometry/mold_surface.hpp"
#include "ladle/particles/particle_kind.hpp"
#include "test_support.hpp"

using namespace ladle;

namespace {

struct Particles {
  std::vector<Vec3> pos, normal, detecting;
  std::vector<int> kind;
  std::vector<double> measure;
  long count(ParticleKind k) const { return std::count(kind.begin(), kind.end(), int(k)); }
};

Particles unpack(const MeshResult& r) {
  Particles p;
  const auto& pc = r.particles;
  p.pos = pc.points;
  const auto* kind = pc.find("kind");
  const auto* normal = pc.find("normal");
  const auto* det = pc.find("detecting_point");
  const auto* measure = pc.find("measure");
  EXPECT_TRUE(kind && normal && det && measure && pc.find("gate_id") && pc.find("layer"));
  for (size_t i = 0; i < pc.points.size(); ++i) {
    p.kind.push_back(int(kind->values[i]));
    p.normal.emplace_back(normal->values[3 * i], normal->values[3 * i + 1], normal->values[3 * i + 2]);
    p.detecting.emplace_back(det->values[3 * i], det->values[3 * i + 1], det->values[3 * i + 2]);
    p.measure.push_back(measure->values[i]);
  }
  return p;
}

std::string error_of(const CaseConfig& c) {
  try {
    build_mesh(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Distance from p to the box [0, L]^3 (zero inside).
double box_distance(const Vec3& p, double L) {
  Vec3 d;
  for (int a = 0; a < 3; ++a) d[a] = std::max({0.0, -p[a], p[a] - L});
  return d.norm();
}

}  // namespace

TEST(Mesher, CubeCountsAreExact) {
  const double L = 10, dx = 1;  // mm
  auto dir = test::temp_dir("cube");
  test::write_ascii_stl(dir / "cube.stl", test::box_triangles(Vec3::Zero(), Vec3::Constant(L)));
  CaseConfig c = test::make_case(dir / "cube.stl", dx);
  MeshResult r = build_mesh(c);
  Particles p = unpack(r);

  EXPECT_EQ(p.count(ParticleKind::Wall), long(6 * std::pow(2 * L / dx, 2)));
  // Ghosts by enumeration: inner-node lattice (i + 1/2) dx, outside, closer than 2h = 2.6 dx.
  long expected_ghosts = 0;
  const double support = 2 * 1.3 * dx;
  for (int i = -6; i < L / dx + 6; ++i)
    for (int j = -6; j < L / dx + 6; ++j)
      for (int k = -6; k < L / dx + 6; ++k) {
        Vec3 q = dx * Vec3(i + 0.5, j + 0.5, k + 0.5);
        double d = box_distance(q, L);
        if (d > 0 && d < support) ++expected_ghosts;
      }
  // Faces alone: 6 (L/dx)^2 per layer, 3 layers within 2.6 dx.
  EXPECT_GT(expected_ghosts, 6 * long(L * L) * 3);
  EXPECT_EQ(p.count(ParticleKind::Ghost), expected_ghosts);
  EXPECT_NEAR(double(r.report["cavity_volume_m3"]), std::pow(L * 1e-3, 3), 1e-9 * std::pow(L * 1e-3, 3));
  EXPECT_NEAR(double(r.report["surface_area_m2"]), 6 * std::pow(L * 1e-3, 2), 1e-12);

  double wall_area = 0;
  for (size_t i = 0; i < p.kind.size(); ++i) {
    if (p.kind[i] == int(ParticleKind::Wall)) {
      wall_area += p.measure[i];
      // On the surface, normal into the cube.
      EXPECT_NEAR(box_distance(p.pos[i] * 1e3, L), 0.0, 1e-9);
      Vec3 probe = p.pos[i] * 1e3 + 0.1 * p.normal[i];
      EXPECT_TRUE(probe.minCoeff() > 0 && probe.maxCoeff() < L);
    }
    if (p.kind[i] == int(ParticleKind::Ghost)) {
      Vec3 a = p.detecting[i] * 1e3;
      EXPECT_TRUE(a.minCoeff() > 0 && a.maxCoeff() < L) << "detecting point outside the cube";
    }
  }
  EXPECT_NEAR(wall_area, 6 * std::pow(L * 1e-3, 2), 1e-12);
  EXPECT_EQ(int(r.report["detecting_points"]["outside_cavity"]), 0);
  EXPECT_EQ(r.cavity.find("cavity")->values.size(), size_t(r.cavity.n_cells()));
}

TEST(Mesher, Fig2LineAndCentralSymmetryIn2D) {
  // A square cavity [0, 20]^2 mm, extruded, sliced at z = 5.
  auto dir = test::temp_dir("square");
  test::write_ascii_stl(dir / "square.stl", test::box_triangles(Vec3::Zero(), Vec3(20, 20, 10)));
  CaseConfig c = test::make_case(dir / "square.stl", 1.0, 2, 5.0);
  Particles p = unpack(build_mesh(c));
  bool line_seen = false, central_seen = false;
  for (size_t i = 0; i < p.kind.size(); ++i) {
    if (p.kind[i] != int(ParticleKind::Ghost)) continue;
    Vec3 a = p.pos[i] * 1e3, d = p.detecting[i] * 1e3;
    EXPECT_NEAR(a.z(), 0.0, 1e-12);
    if ((a - Vec3(7.5, -1.5, 0)).norm() < 1e-9) {  // beside the floor: mirror across y = 0 (Fig. 2a)
      EXPECT_NEAR((d - Vec3(7.5, 1.5, 0)).norm(), 0.0, 1e-9);
      EXPECT_NEAR((p.normal[i] - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
      line_seen = true;
    }
    if ((a - Vec3(-0.5, -1.5, 0)).norm() < 1e-9) {  // diagonal off the corner: through (0, 0) (Fig. 2b)
      EXPECT_NEAR((d - Vec3(0.5, 1.5, 0)).norm(), 0.0, 1e-9);
      central_seen = true;
    }
  }
  EXPECT_TRUE(line_seen);
  EXPECT_TRUE(central_seen);
  EXPECT_EQ(p.count(ParticleKind::Wall), 4 * 40);
  EXPECT_EQ(p.count(ParticleKind::Fluid), 0);

  // A fluid block over the lower half (3D coordinates, projected onto the slice): the inner
  // nodes (i + 1/2) dx of [0, 20] x [0, 10].
  c.fluid_blocks.push_back({"pool", Vec3(-1, 0, -1) * 1e-3, Vec3(21, 10, 11) * 1e-3});
  MeshResult with_pool = build_mesh(c);
  Particles q = unpack(with_pool);
  EXPECT_EQ(q.count(ParticleKind::Fluid), 20 * 10);
  for (size_t i = 0; i < q.kind.size(); ++i)
    if (q.kind[i] == int(ParticleKind::Fluid)) {
      Vec3 f = q.pos[i] * 1e3;
      EXPECT_NEAR(f.x() - std::floor(f.x()), 0.5, 1e-9);
      EXPECT_NEAR(f.y() - std::floor(f.y()), 0.5, 1e-9);
      EXPECT_LT(f.y(), 10.0);
    }

  // Written files read back with the contract's fields.
  write_mesh(c, with_pool);
  PointCloud back = read_vtp(c.mesh_dir() / "particles.vtp");
  EXPECT_EQ(back.points.size(), with_pool.particles.points.size());
  for (const char* f : {"kind", "gate_id", "layer", "measure"}) EXPECT_NO_THROW(back.require(f, 1, "particles.vtp"));
  for (const char* f : {"normal", "detecting_point"}) EXPECT_NO_THROW(back.require(f, 3, "particles.vtp"));
  EXPECT_EQ(back.metadata.at("dimension"), "2");
  ImageGrid mask = read_vti(c.mesh_dir() / "cavity.vti");
  ASSERT_NE(mask.find("cavity"), nullptr);
  ASSERT_NE(mask.find("signed_distance"), nullptr);
  long inside = 0;
  for (double v : mask.find("cavity")->values) inside += v > 0.5;
  EXPECT_EQ(inside, 40 * 40);  // cells of dx/2 in the 20 x 20 mm square
  EXPECT_TRUE(std::filesystem::exists(c.mesh_dir() / "mesh_report.json"));
}

TEST(Mesher, SeedMoldDetectingPointsAreInTheCavity) {
  CaseConfig c = read_case(std::filesystem::path(LADLE_SOURCE_DIR) / "data/cases/seed-high-speed.toml");
  MeshResult r = build_mesh(c);
  Particles p = unpack(r);
  // The reconstructed mold, in mm: cavity plus channel, minus the reversed T.
  auto in_cavity = [](const Vec3& q) {
    bool in = (q.x() > -50 && q.x() < 50 && q.y() > 0 && q.y() < 260) || (q.x() > -5 && q.x() < 5 && q.y() > -20 && q.y() <= 0);
    bool obstacle = (q.x() >= -25 && q.x() <= 25 && q.y() >= 54 && q.y() <= 64) || (q.x() >= -5 && q.x() <= 5 && q.y() >= 64 && q.y() <= 94);
    return in && !obstacle;
  };
  long ghosts = 0;
  for (size_t i = 0; i < p.kind.size(); ++i)
    if (p.kind[i] == int(ParticleKind::Ghost)) {
      ++ghosts;
      EXPECT_TRUE(in_cavity(p.detecting[i] * 1e3)) << (p.detecting[i] * 1e3).transpose();
      EXPECT_FALSE(in_cavity(p.pos[i] * 1e3));
    }
  EXPECT_GT(ghosts, 1000);
  // Gate: 4 layers of 10 inlet particles; no wall particle on the gate segment.
  EXPECT_EQ(p.count(ParticleKind::Inlet), 40);
  for (size_t i = 0; i < p.kind.size(); ++i)
    if (p.kind[i] == int(ParticleKind::Wall)) {
      Vec3 q = p.pos[i] * 1e3;
      EXPECT_FALSE(std::abs(q.y() + 20) < 1e-9 && std::abs(q.x()) < 5) << q.transpose();
    }
  double area = 100 * 260 + 10 * 20 - 50 * 10 - 10 * 30;  // mm2
  EXPECT_NEAR(double(r.report["cavity_area_m2"]), area * 1e-6, 1e-12);
}

TEST(Mesher, ReferenceMeshesDetectingPointsAreInTheCavity) {
  struct Ref {
    const char* file;
    double dx;     // in the file's units
    double scale;  // metres per unit
  };
  for (const Ref& ref : {Ref{"cgt_ring.stl", 3.0, 1e-3}, Ref{"cgt_wedge.stl", 12.0, 1e-3}, Ref{"trixi_pipe.stl", 0.1, 1.0}}) {
    SCOPED_TRACE(ref.file);
    CaseConfig c = test::make_case(std::filesystem::path(LADLE_REFDATA) / "meshes" / ref.file, ref.dx);
    c.mold_unit_scale = ref.scale;
    c.mold_units = ref.scale == 1.0 ? "m" : "mm";
    c.dx = ref.dx * ref.scale;
    MeshResult r = build_mesh(c);
    Particles p = unpack(r);
    auto surface = geometry::import_mold(c.mold_file, c.mold_unit_scale);
    nlohmann::json steps;
    std::vector<std::string> warnings;
    geometry::check_and_repair(surface, c.mold_file.string(), {c.mold_unit_scale, c.mold_units}, steps, warnings, nullptr);
    auto query = geometry::make_triangle_query(surface);
    long ghosts = 0;
    for (size_t i = 0; i < p.kind.size(); ++i)
      if (p.kind[i] == int(ParticleKind::Ghost)) {
        ++ghosts;
        EXPECT_TRUE(query->inside(p.detecting[i]));
      }
    EXPECT_GT(ghosts, 0);
    EXPECT_GT(p.count(ParticleKind::Wall), 0);
    EXPECT_GT(double(r.report["cavity_volume_m3"]), 0.0);
  }
}

TEST(Mesher, MoldWithHolesIsRefused) {
  auto dir = test::temp_dir("holes");
  auto tris = test::box_triangles(Vec3::Zero(), Vec3::Constant(10));
  tris.erase(tris.begin() + 2);  // a triangle of x = 10
  tris.erase(tris.begin());      // a triangle of x = 0: the two holes share no vertex
  test::write_ascii_stl(dir / "open.stl", tris);
  std::string e = error_of(test::make_case(dir / "open.stl", 1.0));
  EXPECT_NE(e.find("open.stl"), std::string::npos) << e;
  EXPECT_NE(e.find("2 holes"), std::string::npos) << e;
  EXPECT_NE(e.find("the largest near ("), std::string::npos) << e;
}

TEST(Mesher, SelfIntersectingMoldIsRefused) {
  auto dir = test::temp_dir("crossing");
  auto tris = test::box_triangles(Vec3::Zero(), Vec3::Constant(10));
  auto other = test::box_triangles(Vec3::Constant(5), Vec3::Constant(15));
  tris.insert(tris.end(), other.begin(), other.end());
  test::write_ascii_stl(dir / "crossing.stl", tris);
  std::string e = error_of(test::make_case(dir / "crossing.stl", 1.0));
  EXPECT_NE(e.find("intersects itself"), std::string::npos) << e;
  EXPECT_NE(e.find("near ("), std::string::npos) << e;
}

TEST(Mesher, InvertedMoldIsRepairedWithAWarning) {
  auto dir = test::temp_dir("inverted");
  test::write_ascii_stl(dir / "inverted.stl", test::box_triangles(Vec3::Zero(), Vec3::Constant(6), true));
  MeshResult r = build_mesh(test::make_case(dir / "inverted.stl", 1.0));
  bool warned = std::any_of(r.warnings.begin(), r.warnings.end(),
                            [](const std::string& w) { return w.find("inverted orientation repaired") != std::string::npos; });
  EXPECT_TRUE(warned);
  EXPECT_NEAR(double(r.report["cavity_volume_m3"]), 216e-9, 1e-15);
  Particles p = unpack(r);
  EXPECT_EQ(p.count(ParticleKind::Wall), 6 * 144);
  for (size_t i = 0; i < p.kind.size(); ++i)
    if (p.kind[i] == int(ParticleKind::Wall)) {
      Vec3 probe = p.pos[i] * 1e3 + 0.1 * p.normal[i];
      EXPECT_TRUE(probe.minCoeff() > 0 && probe.maxCoeff() < 6);
    }
}

TEST(Mesher, GateOffTheSurfaceIsRefusedWithTheDistance) {
  auto dir = test::temp_dir("gate");
  test::write_ascii_stl(dir / "cube.stl", test::box_triangles(Vec3::Zero(), Vec3::Constant(10)));
  CaseConfig c = test::make_case(dir / "cube.stl", 1.0);
  Gate g;
  g.name = "in";
  g.centre = Vec3(5, 5, -3.2) * 1e-3;
  g.normal = Vec3::UnitZ();
  g.width = g.length = 4e-3;
  g.width_direction = Vec3::UnitX();
  c.gates.push_back(g);
  std::string e = error_of(c);
  EXPECT_NE(e.find("gate 'in'"), std::string::npos) << e;
  EXPECT_NE(e.find("3.2 mm off the mold surface"), std::string::npos) << e;

  // On the surface: accepted, 4 layers of 4 x 4 inlet particles, no wall particles on the gate.
  c.gates[0].centre = Vec3(5, 5, 0) * 1e-3;
  Particles p = unpack(build_mesh(c));
  EXPECT_EQ(p.count(ParticleKind::Inlet), 4 * 16);
  EXPECT_EQ(p.count(ParticleKind::Wall), 6 * 400 - 8 * 8);
}

TEST(SurfaceQuery, RowCrossingsAgreeWithThePointTest) {
  // The cube's faces at 0 and 10 mm, its face diagonals at y = z, and rows in face planes and
  // through edges and vertices: the rows' one-ray answer must equal the point test everywhere.
  const double L = 10;
  auto dir = test::temp_dir("rows");
  test::write_ascii_stl(dir / "cube.stl", test::box_triangles(Vec3::Zero(), Vec3::Constant(L)));
  auto surface = geometry::import_mold(dir / "cube.stl", 1.0);  // in mm as metres: only the shape counts
  auto query = geometry::make_triangle_query(surface);
  long rows = 0, inside_points = 0;
  for (double y : {-1.0, 0.0, 0.25, 3.0, 5.0, 7.5, 10.0, 11.0})
    for (double z : {0.0, 0.25, 3.0, 6.125, 10.0}) {
      const Vec3 start(-2.0, y, z);
      const double step = 0.5;
      const int n = 30;  // x from -2 to 12.5: the faces x = 0 and x = 10 are on the row's points
      std::vector<unsigned char> row(n, 7);
      query->inside_row(start, step, n, row.data());
      for (int k = 0; k < n; ++k) {
        const Vec3 p = start + Vec3(k * step, 0, 0);
        EXPECT_EQ(row[size_t(k)], query->inside(p) ? 1 : 0) << "at " << p.transpose();
        inside_points += row[size_t(k)];
      }
      ++rows;
    }
  EXPECT_EQ(rows, 40);
  // Strictly inside: y in {0.25, 3, 5, 7.5}, z in {0.25, 3, 6.125}, x in {0.5 .. 9.5}: 19 points.
  EXPECT_EQ(inside_points, 4 * 3 * 19);
}

TEST(Mesher, SameParticlesAndCavityOnOneAndTwoThreads) {
  CaseConfig c = test::make_case(std::filesystem::path(LADLE_REFDATA) / "meshes" / "cgt_ring.stl", 3.0);
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(1);
  const MeshResult one = build_mesh(c);
  omp_set_num_threads(2);
  const MeshResult two = build_mesh(c);
  omp_set_num_threads(threads_before);
  ASSERT_EQ(one.particles.points.size(), two.particles.points.size());
  EXPECT_TRUE(one.particles.points == two.particles.points);
  ASSERT_EQ(one.particles.fields.size(), two.particles.fields.size());
  for (size_t f = 0; f < one.particles.fields.size(); ++f)
    EXPECT_TRUE(one.particles.fields[f].values == two.particles.fields[f].values) << one.particles.fields[f].name;
  ASSERT_EQ(one.cavity.fields.size(), two.cavity.fields.size());
  for (size_t f = 0; f < one.cavity.fields.size(); ++f)
    EXPECT_TRUE(one.cavity.fields[f].values == two.cavity.fields[f].values) << one.cavity.fields[f].name;
  EXPECT_EQ(one.report.dump(), two.report.dump());
}
