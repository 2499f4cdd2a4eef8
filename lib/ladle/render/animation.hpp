// SPDX-License-Identifier: MIT
#pragma once
/// The fill as an animated WebP (libwebp's animation encoder, Debian libwebp-dev): browsers
/// play it inline in report.html, and it is a fifth of an animated GIF's size for the same
/// frames. Frames are added one at a time, so a long run never holds them all as pixels.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "ladle/analysis/raster.hpp"

namespace ladle::render {

class WebpAnimation {
 public:
  /// Every frame must have this size; `frame_ms` is each frame's time on screen.
  WebpAnimation(int width, int height, int frame_ms, float quality = 80.0f);
  ~WebpAnimation();
  WebpAnimation(const WebpAnimation&) = delete;
  WebpAnimation& operator=(const WebpAnimation&) = delete;

  void add(const analysis::Raster& frame);
  int frames() const { return frames_; }
  /// The file's bytes (the last frame is held for 1.5 s).
  std::vector<std::uint8_t> finish();

 private:
  struct Encoder;
  std::unique_ptr<Encoder> enc_;
  int width_, height_, frame_ms_, frames_ = 0;
  float quality_;
};

}  // namespace ladle::render
