// SPDX-License-Identifier: MIT
#pragma once
/// ladle-mesh as a library call: from the case's mold CAD to composite-boundary particles.
/// No CGAL or assimp type appears here; they live in geometry/*.cpp.
///
/// Contract with the solver (also the content of mesh/particles.vtp), point fields:
///   kind            int  ParticleKind: 0 fluid (initial blocks), 1 Type I wall, 2 Type II ghost, 3 inlet
///   normal          3    unit; Type I: surface normal pointing into the cavity; ghost: direction
///                        from the ghost to its detecting point (d^{AA'}, into the fluid); inlet: the
///                        gate's inward normal; fluid: 0
///   detecting_point 3    ghosts: the mirrored point A' in the fluid (section 2.3, Fig. 2); else = position
///   measure         1    Type I: surface area (3D, m2) or length (2D, m) the particle stands for;
///                        others: dx^dimension
///   gate_id         int  inlet: index into CaseConfig::gates; else -1
///   layer           int  inlet: 0 (front, nearest the gate plane) to 3; else -1
/// Positions are in run coordinates (2D: the slice plane's (u, v) with z = 0).
/// metadata: dimension, dx, h, lattice_origin ("x y z").
///
/// cavity.vti, cell fields at spacing dx/2 over the mold's bounding box plus 3 dx:
///   cavity          int  1 where the cell centre is inside the cavity, 0 in the mold
///   signed_distance 1    m, distance to the mold surface, positive inside the cavity
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ladle/io/case_config.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle {

struct MeshResult {
  PointCloud particles;    ///< the fields listed above
  ImageGrid cavity;        ///< the mask and signed distance listed above
  nlohmann::json report;   ///< the content of mesh_report.json
  std::vector<std::string> warnings;
};

/// Runs every step of ladle-mesh (import, check and repair, slice in 2D, sample). Prints each
/// step's outcome to `log` when given. Throws InputError for bad input.
MeshResult build_mesh(const CaseConfig& config, std::FILE* log = nullptr);

/// Writes particles.vtp, cavity.vti and mesh_report.json into config.mesh_dir(), atomically.
void write_mesh(const CaseConfig& config, const MeshResult& result);

}  // namespace ladle
