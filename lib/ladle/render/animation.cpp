// SPDX-License-Identifier: MIT
#include "ladle/render/animation.hpp"

#include <webp/encode.h>
#include <webp/mux.h>

#include <stdexcept>
#include <string>

namespace ladle::render {

struct WebpAnimation::Encoder {
  WebPAnimEncoder* enc = nullptr;
  ~Encoder() {
    if (enc) WebPAnimEncoderDelete(enc);
  }
};

WebpAnimation::WebpAnimation(int width, int height, int frame_ms, float quality)
    : enc_(std::make_unique<Encoder>()), width_(width), height_(height), frame_ms_(frame_ms), quality_(quality) {
  WebPAnimEncoderOptions options;
  if (!WebPAnimEncoderOptionsInit(&options)) throw std::runtime_error("libwebp: version mismatch");
  options.anim_params.loop_count = 0;  // forever
  enc_->enc = WebPAnimEncoderNew(width, height, &options);
  if (!enc_->enc) throw std::runtime_error("libwebp: cannot make an animation encoder");
}

WebpAnimation::~WebpAnimation() = default;

void WebpAnimation::add(const analysis::Raster& frame) {
  if (frame.width() != width_ || frame.height() != height_)
    throw std::runtime_error("animation frame of " + std::to_string(frame.width()) + " x " +
                             std::to_string(frame.height()) + " pixels, not " + std::to_string(width_) + " x " +
                             std::to_string(height_));
  WebPConfig config;
  if (!WebPConfigInit(&config)) throw std::runtime_error("libwebp: version mismatch");
  config.quality = quality_;
  config.method = 2;  // fast: a frame of 1 Mpixel in about 50 ms
  WebPPicture pic;
  if (!WebPPictureInit(&pic)) throw std::runtime_error("libwebp: version mismatch");
  pic.width = width_;
  pic.height = height_;
  pic.use_argb = 1;
  const bool ok = WebPPictureImportRGB(&pic, frame.rgb().data(), 3 * width_) &&
                  WebPAnimEncoderAdd(enc_->enc, &pic, frames_ * frame_ms_, &config);
  WebPPictureFree(&pic);
  if (!ok) throw std::runtime_error(std::string("libwebp: ") + WebPAnimEncoderGetError(enc_->enc));
  ++frames_;
}

std::vector<std::uint8_t> WebpAnimation::finish() {
  if (!WebPAnimEncoderAdd(enc_->enc, nullptr, frames_ * frame_ms_ + 1500, nullptr))
    throw std::runtime_error(std::string("libwebp: ") + WebPAnimEncoderGetError(enc_->enc));
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAssemble(enc_->enc, &data))
    throw std::runtime_error(std::string("libwebp: ") + WebPAnimEncoderGetError(enc_->enc));
  std::vector<std::uint8_t> out(data.bytes, data.bytes + data.size);
  WebPDataClear(&data);
  return out;
}

}  // namespace ladle::render
