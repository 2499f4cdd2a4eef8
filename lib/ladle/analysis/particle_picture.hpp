// SPDX-License-Identifier: MIT
#pragma once
/// Pictures of a solver snapshot: fluid particles coloured by speed, pressure or (hot metal)
/// temperature over the mold
/// (grey) and the cavity (white), as in the seed paper's Figs. 6, 7, 9 and 10. 2D runs draw the
/// plane; 3D runs draw two projections side by side, from above (x-y) and from the front
/// (x-z), with the mold's silhouette and farther particles darker.
#include <string>
#include <vector>

#include "ladle/analysis/occupancy.hpp"
#include "ladle/analysis/raster.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle::analysis {

enum class ParticleField { Speed, Pressure, Temperature };  ///< temperature shown in °C

struct ParticlePictureOptions {
  ParticleField field = ParticleField::Speed;
  double low = 0.0, high = 0.0;  ///< colour range; high <= low: the snapshot's 0.5-99.5 percentiles
  int max_side = 640;            ///< longest side of the picture, pixels
  std::string title;
};

/// The fluid (kind 0) particles of a snapshot and the options' field at each, with the colour
/// range (the options' own, or the 0.5-99.5 percentiles). Throws InputError when the field is missing.
struct ParticleValues {
  std::vector<size_t> fluid;   ///< indices into the snapshot
  std::vector<double> value;   ///< per fluid particle
  double low = 0, high = 1;
};
ParticleValues particle_values(const PointCloud& snapshot, const ParticlePictureOptions& options);

/// Renders fluid (kind 0) particles of `snapshot` over `mask`; a colour bar and the title
/// are drawn below. Throws InputError when the snapshot lacks the field.
Raster render_particles(const CavityMask& mask, const PointCloud& snapshot, const ParticlePictureOptions& options);

}  // namespace ladle::analysis
