#include "common/image/image.h"

#include <algorithm>

#include "common/util/error.h"

namespace duo {

Image::Image(int width, int height, std::vector<std::string> channels)
    : width_(width), height_(height), channels_(std::move(channels)),
      data_(std::size_t(width) * std::size_t(height) * channels_.size(), 0.0f) {}

int Image::find_channel(std::string_view name) const {
  auto it = std::find(channels_.begin(), channels_.end(), name);
  return it == channels_.end() ? -1 : int(it - channels_.begin());
}

int Image::channel(std::string_view name) const {
  int c = find_channel(name);
  if (c < 0) throw InputError("image has no channel '" + std::string(name) + "'");
  return c;
}

}  // namespace duo
