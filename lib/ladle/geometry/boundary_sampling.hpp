// SPDX-License-Identifier: MIT
#pragma once
/// Internal to ladle_geometry: the composite wall of the seed paper, section 2.3 (Fig. 1):
/// Type I particles on the surface at dx/2, Type II ghosts on the fluid lattice inside the mold
/// with detecting points by the projective rule of Fig. 2.
#include <functional>
#include <vector>

#include "ladle/geometry/mold_surface.hpp"

namespace ladle::geometry {

/// A Type I particle: on the surface, `normal` into the cavity, `measure` the length (2D) or
/// area (3D) of surface it stands for.
struct WallSample {
  Vec3 position;
  Vec3 normal;
  Real measure = 0;
};

/// 2D: per segment, the centres of n = max(1, round(len / (dx/2))) equal pieces.
std::vector<WallSample> sample_segments(const std::vector<Segment2>& segments, Real dx);

/// 3D: a dx/2 lattice per plane (offset dx/4, frame from the plane alone, so coplanar
/// triangles share one lattice), then thinning closer than dx/4; triangle areas shared out.
std::vector<WallSample> sample_triangles(const TriangleSurface& surface, Real dx);

/// The inner-node lattice shared by fluid, ghosts and (through its origin) inlets.
struct Lattice {
  Vec3 origin = Vec3::Zero();
  Real dx = 1;
  int dimension = 3;
  std::array<long, 3> lo{0, 0, 0}, hi{0, 0, 0};  ///< inclusive index range
  Vec3 point(long i, long j, long k) const { return origin + dx * Vec3(Real(i), Real(j), dimension == 3 ? Real(k) : 0.0); }
};

/// A Type II ghost A with its detecting point A' = 2c - A (c: the closest surface point):
/// line symmetry when c lies inside a face or segment (Fig. 2a), central symmetry about a
/// corner when c is a vertex (Fig. 2b).
struct Ghost {
  Vec3 position;
  Vec3 detecting_point;
  Vec3 normal;         ///< (A' - A) / |A' - A|, into the fluid
  Vec3 surface_point;  ///< c
};

struct GhostCounts {
  long mirrored_outside = 0;  ///< A' = 2c - A fell outside the cavity
  long pulled_back = 0;       ///< ... and c + dx/2 normal was used instead
  long dropped = 0;           ///< ... and neither was inside: no ghost
  long thin_wall = 0;         ///< cavity again behind the ghost within the support: thin mold wall
};

/// Lattice points outside the cavity closer than `support` to the surface, and the lattice
/// points inside the cavity for which `want_fluid` is true. Parallel over lattice points.
void classify_lattice(const SurfaceQuery& query, const Lattice& lattice, Real support,
                      const std::function<bool(const Vec3&)>& want_fluid, std::vector<Ghost>& ghosts,
                      std::vector<Vec3>& fluid, GhostCounts& counts);

}  // namespace ladle::geometry
