// SPDX-License-Identifier: MIT
#pragma once
/// A tiny headless rasterizer for report pictures: RGB images, rectangles, lines, a 3x5 pixel
/// font, PNG encoding (vtkPNGWriter, in the .cpp) and base64 data URIs. Cell fields of the
/// cavity grid are drawn directly (2D) or as three orthogonal mid-plane slices (3D).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ladle/analysis/occupancy.hpp"

namespace ladle::analysis {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class Raster {
 public:
  Raster(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, Rgb c);
  /// Copies one row of width() RGB pixels.
  void set_row(int y, const std::uint8_t* rgb);
  Rgb get(int x, int y) const;
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);  ///< inclusive corners
  void rect_outline(int x0, int y0, int x1, int y1, Rgb c, int thickness = 1);
  void line(int x0, int y0, int x1, int y1, Rgb c);
  /// Text in a 3x5 pixel font (digits, letters, . - : / % and space), `scale` pixels per dot.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 2);
  static int text_width(const std::string& s, int scale = 2) { return int(s.size()) * 4 * scale; }
  void blit(const Raster& src, int x, int y);
  const std::vector<std::uint8_t>& rgb() const { return data_; }  ///< row-major, top row first

 private:
  int w_, h_;
  std::vector<std::uint8_t> data_;
};

/// PNG bytes of the image.
std::vector<std::uint8_t> encode_png(const Raster& image);
/// The RGB image of a PNG file (its alpha dropped); throws std::runtime_error naming the file.
Raster read_png(const std::string& file);
std::string base64_encode(const std::vector<std::uint8_t>& bytes);
/// "data:image/png;base64,..."
std::string png_data_uri(const std::vector<std::uint8_t>& png);

/// Perceptually ordered colour map (viridis-like), t in [0, 1].
Rgb colour_map(double t);

/// A box drawn over a picture (pore, last-to-fill region), in run coordinates.
struct Marker {
  Vec3 bbox_min = Vec3::Zero(), bbox_max = Vec3::Zero();
  Rgb colour = {255, 0, 0};
  std::string label;
};

/// Draws a per-cell colour over the mask's grid: 2D the grid itself (y up), 3D the mid-plane
/// slices normal to z, y and x side by side. Each slice is scaled to at most `max_side` pixels
/// (a whole number of pixels per cell where the grid fits, else nearest-cell downsampling). Markers are projected onto every slice.
Raster render_cells(const CavityMask& mask, const std::function<Rgb(Index)>& cell_colour,
                    const std::vector<Marker>& markers = {}, int max_side = 640);

/// A horizontal colour bar with its end values, for a field picture's legend.
Raster colour_bar(int width, const std::string& low, const std::string& high);

}  // namespace ladle::analysis
