// SPDX-License-Identifier: MIT
#include "ladle/analysis/raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <cstring>
#include <map>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

namespace ladle::analysis {

Raster::Raster(int width, int height, Rgb bg) : w_(std::max(1, width)), h_(std::max(1, height)) {
  data_.resize(size_t(w_) * size_t(h_) * 3);
  for (size_t p = 0; p < data_.size(); p += 3) data_[p] = bg.r, data_[p + 1] = bg.g, data_[p + 2] = bg.b;
}

void Raster::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  const size_t p = (size_t(y) * size_t(w_) + size_t(x)) * 3;
  data_[p] = c.r, data_[p + 1] = c.g, data_[p + 2] = c.b;
}

void Raster::set_row(int y, const std::uint8_t* rgb) {
  if (y < 0 || y >= h_) return;
  std::memcpy(data_.data() + size_t(y) * size_t(w_) * 3, rgb, size_t(w_) * 3);
}

Rgb Raster::get(int x, int y) const {
  const size_t p = (size_t(y) * size_t(w_) + size_t(x)) * 3;
  return {data_[p], data_[p + 1], data_[p + 2]};
}

void Raster::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  for (int y = std::max(0, y0); y <= std::min(h_ - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(w_ - 1, x1); ++x) set(x, y, c);
}

void Raster::rect_outline(int x0, int y0, int x1, int y1, Rgb c, int t) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  fill_rect(x0, y0, x1, y0 + t - 1, c);
  fill_rect(x0, y1 - t + 1, x1, y1, c);
  fill_rect(x0, y0, x0 + t - 1, y1, c);
  fill_rect(x1 - t + 1, y0, x1, y1, c);
}

void Raster::line(int x0, int y0, int x1, int y1, Rgb c) {
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    set(x0, y0, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

namespace {
// 3x5 glyphs, one row per 3-bit value (bit 2 = left column).
const std::map<char, std::array<int, 5>>& font() {
  static const std::map<char, std::array<int, 5>> f = {
      {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
      {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
      {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
      {':', {0, 2, 0, 2, 0}}, {'/', {1, 1, 2, 4, 4}}, {'%', {5, 1, 2, 4, 5}}, {' ', {0, 0, 0, 0, 0}},
      {'A', {2, 5, 7, 5, 5}}, {'B', {6, 5, 6, 5, 6}}, {'C', {7, 4, 4, 4, 7}}, {'D', {6, 5, 5, 5, 6}},
      {'E', {7, 4, 6, 4, 7}}, {'F', {7, 4, 6, 4, 4}}, {'G', {7, 4, 5, 5, 7}}, {'H', {5, 5, 7, 5, 5}},
      {'I', {7, 2, 2, 2, 7}}, {'J', {1, 1, 1, 5, 7}}, {'K', {5, 5, 6, 5, 5}}, {'L', {4, 4, 4, 4, 7}},
      {'M', {5, 7, 7, 5, 5}}, {'N', {6, 5, 5, 5, 5}}, {'O', {7, 5, 5, 5, 7}}, {'P', {7, 5, 7, 4, 4}},
      {'Q', {7, 5, 5, 7, 1}}, {'R', {7, 5, 6, 5, 5}}, {'S', {7, 4, 7, 1, 7}}, {'T', {7, 2, 2, 2, 2}},
      {'U', {5, 5, 5, 5, 7}}, {'V', {5, 5, 5, 5, 2}}, {'W', {5, 5, 7, 7, 5}}, {'X', {5, 5, 2, 5, 5}},
      {'Y', {5, 5, 2, 2, 2}}, {'Z', {7, 1, 2, 4, 7}}, {'=', {0, 7, 0, 7, 0}}};
  return f;
}
}  // namespace

void Raster::text(int x, int y, const std::string& s, Rgb c, int scale) {
  int cx = x;
  for (char ch : s) {
    char u = char(std::toupper(static_cast<unsigned char>(ch)));
    auto it = font().find(u);
    if (it != font().end())
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (it->second[size_t(row)] & (4 >> col))
            fill_rect(cx + col * scale, y + row * scale, cx + col * scale + scale - 1, y + row * scale + scale - 1, c);
    cx += 4 * scale;
  }
}

void Raster::blit(const Raster& src, int x, int y) {
  for (int j = 0; j < src.height(); ++j)
    for (int i = 0; i < src.width(); ++i) set(x + i, y + j, src.get(i, j));
}

std::vector<std::uint8_t> encode_png(const Raster& image) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(image.width(), image.height(), 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
  // VTK images start at the bottom row.
  const size_t row = size_t(image.width()) * 3;
  for (int y = 0; y < image.height(); ++y)
    std::memcpy(dst + size_t(image.height() - 1 - y) * row, image.rgb().data() + size_t(y) * row, row);
  vtkNew<vtkPNGWriter> w;
  w->SetInputData(img);
  w->SetCompressionLevel(1);  // half the time of the default 5, for a tenth more bytes
  w->WriteToMemoryOn();
  w->Write();
  vtkUnsignedCharArray* out = w->GetResult();
  if (!out || out->GetNumberOfTuples() == 0) throw std::runtime_error("PNG encoding failed");
  const auto* p = out->GetPointer(0);
  return std::vector<std::uint8_t>(p, p + out->GetNumberOfTuples() * out->GetNumberOfComponents());
}

Raster read_png(const std::string& file) {
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(file.c_str())) throw std::runtime_error(file + ": not a PNG file");
  r->SetFileName(file.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const int comps = img->GetNumberOfScalarComponents();
  if (img->GetScalarType() != VTK_UNSIGNED_CHAR || comps < 3) throw std::runtime_error(file + ": not an 8-bit RGB PNG");
  Raster out(dims[0], dims[1]);
  const auto* px = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const unsigned char* p = px + size_t(comps) * (size_t(y) * dims[0] + x);
      out.set(x, dims[1] - 1 - y, Rgb{p[0], p[1], p[2]});  // VTK's rows start at the bottom
    }
  return out;
}

std::string base64_encode(const std::vector<std::uint8_t>& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned(in[i]) << 16) | (unsigned(in[i + 1]) << 8) | in[i + 2];
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = unsigned(in[i]) << 16;
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned(in[i]) << 16) | (unsigned(in[i + 1]) << 8);
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string png_data_uri(const std::vector<std::uint8_t>& png) { return "data:image/png;base64," + base64_encode(png); }

Rgb colour_map(double t) {
  // Viridis, sampled at 9 stops, linear in between.
  static const double s[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                 {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int a = std::min(7, int(t));
  const double f = t - a;
  auto mix = [&](int k) { return std::uint8_t(std::lround(s[a][k] + f * (s[a + 1][k] - s[a][k]))); };
  return {mix(0), mix(1), mix(2)};
}

Raster render_cells(const CavityMask& mask, const std::function<Rgb(Index)>& cell_colour,
                    const std::vector<Marker>& markers, int max_side) {
  struct Slice {
    int u, v, n, index;
  };
  std::vector<Slice> slices;
  if (mask.dimension == 2 || mask.cells[2] == 1) slices.push_back({0, 1, 2, 0});
  else {
    slices.push_back({0, 1, 2, mask.cells[2] / 2});
    slices.push_back({0, 2, 1, mask.cells[1] / 2});
    slices.push_back({1, 2, 0, mask.cells[0] / 2});
  }
  const int gap = 8;
  std::vector<Raster> parts;
  for (const auto& s : slices) {
    const int nu = mask.cells[s.u], nv = mask.cells[s.v];
    // Whole pixels per cell where the grid fits (crisp cells), else a fractional downsample.
    double scale = double(max_side) / std::max(nu, nv);
    scale = scale >= 1.0 ? std::min(8.0, std::floor(scale)) : scale;
    const int W = std::max(1, int(std::lround(nu * scale))), H = std::max(1, int(std::lround(nv * scale)));
    Raster r(W, H, {255, 255, 255});
    for (int py = 0; py < H; ++py)
      for (int px = 0; px < W; ++px) {
        std::array<int, 3> ijk{};
        ijk[size_t(s.u)] = std::min(nu - 1, int(px / scale));
        ijk[size_t(s.v)] = std::min(nv - 1, int((H - 1 - py) / scale));
        ijk[size_t(s.n)] = s.index;
        r.set(px, py, cell_colour(mask.index(ijk[0], ijk[1], ijk[2])));
      }
    for (const auto& m : markers) {
      auto to_px = [&](double x, int a) { return (x - mask.origin[a]) / mask.spacing * scale; };
      const int x0 = int(std::floor(to_px(m.bbox_min[s.u], s.u))) - 2;
      const int x1 = int(std::ceil(to_px(m.bbox_max[s.u], s.u))) + 1;
      const int y0 = H - 1 - (int(std::ceil(to_px(m.bbox_max[s.v], s.v))) + 1);
      const int y1 = H - 1 - (int(std::floor(to_px(m.bbox_min[s.v], s.v))) - 2);
      r.rect_outline(x0, y0, x1, y1, m.colour, 2);
      if (!m.label.empty()) {
        const int tx = std::clamp(x1 + 3, 0, std::max(0, W - Raster::text_width(m.label)));
        const int ty = std::clamp(y0, 0, std::max(0, H - 10));
        r.fill_rect(tx - 1, ty - 1, tx + Raster::text_width(m.label) - 1, ty + 10, {255, 255, 255});
        r.text(tx, ty, m.label, m.colour, 2);
      }
    }
    parts.push_back(std::move(r));
  }
  int W = 0, H = 0;
  for (const auto& p : parts) W += p.width() + (W ? gap : 0), H = std::max(H, p.height());
  Raster out(W, H, {255, 255, 255});
  int x = 0;
  for (const auto& p : parts) {
    out.blit(p, x, 0);
    x += p.width() + gap;
  }
  return out;
}

Raster colour_bar(int width, const std::string& low, const std::string& high) {
  Raster r(width, 30, {255, 255, 255});
  for (int x = 0; x < width; ++x) r.fill_rect(x, 0, x, 14, colour_map(double(x) / std::max(1, width - 1)));
  r.text(0, 18, low, {0, 0, 0}, 2);
  r.text(width - Raster::text_width(high), 18, high, {0, 0, 0}, 2);
  return r;
}

}  // namespace ladle::analysis
