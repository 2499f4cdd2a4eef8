// SPDX-License-Identifier: MIT
#pragma once
/// Bubbles of entrapped air from one detection of the dry regions to the next: which region
/// continues which bubble, and where each bubble's air goes when regions close, merge, split,
/// vent or vanish. Pure bookkeeping on cell labels, no SPH (air/air_model.hpp does that).
///
/// The air is carried as a mass (kg; 2D: kg per metre of depth). Every bubble's air closed at
/// the atmosphere's state (p_atm, rho_atm) and has been compressed along one isentrope since
/// (kappa = 1.4) or one isotherm (kappa = 1), so its pressure follows from its density alone:
///   p = p_atm (m / (rho_atm V))^kappa,                                         (A1)
/// which is p V^kappa = const for a fixed mass. Masses add when bubbles merge, where p V^kappa
/// would not; a split divides the mass by the volume each part takes of the old bubble. Air
/// comes only from the atmosphere: a closed region that overlaps no old bubble and no vented
/// air (a void opened inside the metal, at the liquid's tension floor) holds none and is not a
/// bubble; at the run's first detection every closed region is air.
#include <cstdint>
#include <string>
#include <vector>

#include "ladle/core/types.hpp"
#include "ladle/io/state_file.hpp"

namespace ladle {

/// What a dry region is at one detection.
enum class DryKind : std::uint8_t {
  Vented,           ///< touches a vent or the grid's open border: atmospheric, gauge 0
  BelowResolution,  ///< fewer cells than a (2 dx)^d block: not resolved, atmospheric
  Bubble,           ///< closed: a bubble with its own pressure
};

struct Bubble {
  int id = 0;                   ///< stable over the bubble's life; new ids count up
  Index cells = 0;              ///< cells of the dx/2 grid
  Real volume = 0;              ///< m3 (2D: m2)
  Real air_mass = 0;            ///< kg (2D: kg/m)
  Real pressure = 0;            ///< Pa, absolute, Eq. (A1)
  Vec3 centroid = Vec3::Zero(); ///< m
  Real closed_at = 0;           ///< s, when its first part closed
  Index wall_faces = 0;         ///< cell faces it shares with the mold (air leaks through a permeable wall)
  Real vent_area = 0;           ///< m2 (2D: m): the orifice vents it touches, Eq. (A5) of air/air_model.hpp
  /// The volume measure of air/air_model.hpp, Eq. (A2): the volume at the last detection and
  /// the particle sum L it is measured against.
  Real detected_volume = 0, detected_liquid = 0;
  /// Closed at this detection: its air mass is set from its first volume (then p = p_atm).
  /// Cleared in the same step, so never saved.
  bool fresh = false;
  /// Detected this step: detected_liquid is set by the step's first sum. Never saved, as fresh.
  bool liquid_pending = false;
};

/// One thing that happened to a bubble at a detection.
struct BubbleEvent {
  Real time = 0;
  int id = 0;
  std::string what;  ///< "closed", "merged <ids>", "split from <id>", "vented", "collapsed", "below_resolution"
  Bubble last;       ///< the bubble as it was (events that end it) or is (the others)
};

/// The regions of one detection as the tracker needs them.
struct DryRegions {
  std::vector<int> label;         ///< per cell: region index, -1 wet or mold
  std::vector<DryKind> kind;      ///< per region
  std::vector<Index> cells;       ///< per region
  std::vector<Vec3> centroid;     ///< per region, m
  std::vector<Index> wall_faces;  ///< per region
  std::vector<Real> vent_area;    ///< per region: the areas of the orifice vents it touches (empty: none)
};

/// Carries the bubbles from one detection to the next.
class BubbleTracker {
 public:
  /// Cell tags between detections: a bubble's index in bubbles(), or one of these.
  static constexpr int kNoAir = -1, kVentedAir = -2;

  BubbleTracker() = default;
  BubbleTracker(Real atmospheric_pressure, Real atmospheric_density, Real kappa, Real cell_volume)
      : p_atm_(atmospheric_pressure), rho_atm_(atmospheric_density), kappa_(kappa), cell_volume_(cell_volume) {}

  /// The new bubbles from this detection's regions; appends what happened to `events`.
  void update(const DryRegions& regions, Real time, std::vector<BubbleEvent>& events);

  const std::vector<Bubble>& bubbles() const { return bubbles_; }
  std::vector<Bubble>& bubbles() { return bubbles_; }
  /// Per cell: a bubble index, kNoAir or kVentedAir, as of the last update.
  const std::vector<int>& cell_tags() const { return tags_; }
  /// Air that left the bubbles: through vents (when a bubble opened) and lost below resolution.
  Real vented_air_mass() const { return vented_mass_; }
  Real lost_air_mass() const { return lost_mass_; }
  /// Eq. (A1).
  Real pressure(Real air_mass, Real volume) const;
  Real atmospheric_density() const { return rho_atm_; }
  Real cell_volume() const { return cell_volume_; }

  /// Everything update() carries (checkpoints).
  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);
  static void write_bubble(StateWriter& out, const Bubble& b);
  static Bubble read_bubble(StateReader& in);

 private:
  Real p_atm_ = 101325, rho_atm_ = 1.2, kappa_ = 1.4, cell_volume_ = 1;
  std::vector<Bubble> bubbles_;
  std::vector<int> tags_;
  int next_id_ = 1;
  Real vented_mass_ = 0, lost_mass_ = 0;
};

}  // namespace ladle
