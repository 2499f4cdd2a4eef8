// SPDX-License-Identifier: MIT
#pragma once
/// Pictures of a run drawn by VTK's own renderer (headless: render/headless.hpp), as a gating
/// engineer reads a commercial casting code's: in 3D the metal's surface (an iso-surface of
/// the wet cells) inside a translucent mold, the pores as solid regions coloured by the gauge
/// pressure of their air and labelled with id and volume, and the fill time as a colour map on
/// the cavity's surface; in 2D the same fields on the plane, and particles drawn as discs of
/// their size. No VTK type appears here: scenes are the cavity grid's plain fields.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ladle/analysis/raster.hpp"
#include "ladle/core/case_types.hpp"
#include "ladle/core/types.hpp"
#include "ladle/voids/cavity_grid.hpp"

namespace ladle::render {

/// How a picture looks at the run. `up` is the direction drawn upwards (against gravity).
struct Frame {
  int width = 1280, height = 960;  ///< pixels
  PictureView view = PictureView::Isometric;
  Vec3 up = Vec3::UnitZ();
  /// false (animation frames): translucency without depth peeling, which takes llvmpipe four
  /// passes over the screen (the order of overlapping translucent surfaces may then be wrong),
  /// and the metal's surface not smoothed after its blur (the cells' steps may show).
  bool fine = true;
  bool has_focus = false;          ///< close-up: fit this box instead of the whole cavity
  Vec3 focus_min = Vec3::Zero(), focus_max = Vec3::Zero();
};

/// The longest side of a full-size picture: 1280 (3D, 1280 x 960) or 1400 pixels (2D).
inline int picture_side(const CavityMask& mask) { return mask.dimension == 3 ? 1280 : 1400; }

/// A frame for pictures of `mask`: 3D `side` x 3/4 `side`; 2D the cavity's shape with `side`
/// pixels on its longest side (at least 200 on the other). Sizes are even (the animation's
/// chroma planes).
Frame cavity_frame(const CavityMask& mask, int side, const Vec3& up, PictureView view = PictureView::Isometric);

/// A text drawn at a point of the run (a pore's or a region's centroid).
struct Label {
  Vec3 at = Vec3::Zero();
  std::string text;
};

/// Cell codes of FillScene::air besides pore ids (> 0).
inline constexpr int kNoAir = 0, kVentedAir = -1, kBelowResolution = -2;

/// One moment of the fill on the cavity grid.
struct FillScene {
  std::vector<std::uint8_t> wet;   ///< per cell: 1 metal (the wet/dry rule of voids/)
  std::vector<int> air;            ///< per cell: pore id (> 0), kNoAir, kVentedAir, kBelowResolution
  std::vector<int> pore_ids;       ///< the ids present, with their air's gauge pressure (Pa; NaN unknown)
  std::vector<double> pore_gauge_pressure;
  /// The pressure colours' end, Pa (+-); 0: the largest |gauge pressure|. At least 100 Pa.
  double pressure_scale = 0;
  std::vector<Label> labels;
  std::string title;
};

/// Particles coloured by a value, drawn as discs (2D) or balls (3D) of radius `radius`.
struct ParticleScene {
  std::vector<Vec3> position;
  std::vector<double> value;
  double low = 0, high = 1;        ///< colour range
  std::string value_name;          ///< the colour bar's title, with its unit
  Real radius = 0;                 ///< m
  std::string title;
};

/// Draws pictures of one cavity. Needs a display (HeadlessDisplay) for its lifetime. The mold's
/// surface is built once, from the cavity mask.
class Renderer {
 public:
  explicit Renderer(const CavityMask& mask);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  analysis::Raster fill(const FillScene& scene, const Frame& frame);
  /// fill_time: per cell, s (NaN: never wet, or mold).
  analysis::Raster fill_time(const std::vector<double>& fill_time, const std::vector<Label>& labels,
                             const std::string& title, const Frame& frame);
  analysis::Raster particles(const ParticleScene& scene, const Frame& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The tolerant difference of two pictures (tests of the renderer): the share of pixels whose
/// largest channel difference exceeds `threshold` (0-255). Pictures of other sizes differ wholly (1).
double differing_share(const analysis::Raster& a, const analysis::Raster& b, int threshold);

}  // namespace ladle::render
