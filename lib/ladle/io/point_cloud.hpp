// SPDX-License-Identifier: MIT
#pragma once
/// Plain containers for what goes in and out of VTK files, so no VTK type reaches a header.
#include <deque>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ladle/core/types.hpp"

namespace ladle {

/// One named per-point array: `components` values per point, stored point-major.
struct PointField {
  std::string name;
  int components = 1;
  bool integer = false;         ///< written as Int32 when true, Float64 otherwise
  std::vector<double> values;   ///< size = n_points * components
};

/// Points with named fields and string metadata (written as VTK FieldData).
struct PointCloud {
  std::vector<Vec3> points;
  std::deque<PointField> fields;  ///< a deque: references from add_field stay valid
  std::map<std::string, std::string> metadata;

  PointField& add_field(const std::string& name, int components, bool integer = false);
  const PointField* find(const std::string& name) const;
  /// Throws InputError naming `file` when the field is missing or has the wrong shape.
  const PointField& require(const std::string& name, int components, const std::string& file) const;
};

/// A uniform grid of cells (VTK ImageData, cell data) with named fields.
struct ImageGrid {
  Vec3 origin = Vec3::Zero();           ///< m, corner of cell (0,0,0)
  Real spacing = 1.0;                   ///< m, cubic cells
  std::array<int, 3> cells = {1, 1, 1}; ///< cell counts (1 along z in 2D)
  std::deque<PointField> fields;        ///< cell fields, size = n_cells * components
  std::map<std::string, std::string> metadata;

  Index n_cells() const { return Index(cells[0]) * cells[1] * cells[2]; }
  Index index(int i, int j, int k) const { return (Index(k) * cells[1] + j) * cells[0] + i; }
  Vec3 centre(int i, int j, int k) const {
    return origin + spacing * Vec3(i + 0.5, j + 0.5, cells[2] == 1 ? 0.0 : k + 0.5);
  }
  PointField& add_field(const std::string& name, int components, bool integer = false);
  const PointField* find(const std::string& name) const;
};

/// Writes `.vtp` (binary, appended) atomically, with `ladle_format_version` in FieldData.
void write_vtp(const std::filesystem::path& path, const PointCloud& cloud);
/// Reads a `.vtp`; throws InputError on a missing file or a format-version mismatch.
PointCloud read_vtp(const std::filesystem::path& path);

/// Writes `.vti` with cell data atomically; z extent collapses in 2D.
void write_vti(const std::filesystem::path& path, const ImageGrid& grid);
ImageGrid read_vti(const std::filesystem::path& path);

/// Writes a ParaView `.pvd` time-series index of (time, file relative to the pvd).
void write_pvd(const std::filesystem::path& path, const std::vector<std::pair<double, std::string>>& entries);
/// Reads a `.pvd` index; returns (time, absolute path).
std::vector<std::pair<double, std::filesystem::path>> read_pvd(const std::filesystem::path& path);

}  // namespace ladle
