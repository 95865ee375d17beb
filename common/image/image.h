#pragma once
// A float image with named channels, stored interleaved, row 0 at the top.
// Channel names follow OpenEXR's layer.channel convention: the beauty is R, G, B;
// other channels are e.g. depth, normal.X, albedo.R, visibility.<light>, objectid.
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/util/large_buffer.h"

namespace duo {

class Image {
 public:
  Image() = default;
  Image(int width, int height, std::vector<std::string> channels);

  int width() const { return width_; }
  int height() const { return height_; }
  int channel_count() const { return int(channels_.size()); }
  const std::vector<std::string>& channels() const { return channels_; }

  // Index of the channel called `name`, or -1.
  int find_channel(std::string_view name) const;
  // Index of the channel called `name`; throws InputError when it is absent.
  int channel(std::string_view name) const;
  bool has_channel(std::string_view name) const { return find_channel(name) >= 0; }

  float& at(int x, int y, int c) { return data_[index(x, y) + c]; }
  float at(int x, int y, int c) const { return data_[index(x, y) + c]; }
  std::span<float> pixel(int x, int y) { return {data_.data() + index(x, y), channels_.size()}; }
  std::span<const float> pixel(int x, int y) const { return {data_.data() + index(x, y), channels_.size()}; }

  FloatBuffer& data() { return data_; }
  const FloatBuffer& data() const { return data_; }

  // Free-form string metadata, stored as EXR header attributes "duorender:<key>".
  std::map<std::string, std::string> metadata;

 private:
  std::size_t index(int x, int y) const {
    return (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * channels_.size();
  }
  int width_ = 0, height_ = 0;
  std::vector<std::string> channels_;
  FloatBuffer data_;  // huge pages: common/util/large_buffer.h
};

}  // namespace duo
