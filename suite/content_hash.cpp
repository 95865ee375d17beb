#include "suite/content_hash.h"

#include <bit>
#include <cmath>
#include <cstdio>

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace duo::suite {

ContentHash::ContentHash() : state_(XXH3_createState()) { XXH3_128bits_reset(static_cast<XXH3_state_t*>(state_)); }
ContentHash::~ContentHash() { XXH3_freeState(static_cast<XXH3_state_t*>(state_)); }

ContentHash& ContentHash::bytes(const void* data, std::size_t size) {
  XXH3_128bits_update(static_cast<XXH3_state_t*>(state_), data, size);
  return *this;
}

ContentHash& ContentHash::integer(std::int64_t x) {
  // Little-endian bytes whatever the host.
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(std::uint64_t(x) >> (8 * i));
  return bytes(b, sizeof b);
}

ContentHash& ContentHash::number(double x) {
  if (std::isnan(x)) x = std::nan("");
  return integer(std::int64_t(std::bit_cast<std::uint64_t>(x)));
}

ContentHash& ContentHash::text(std::string_view s) {
  integer(std::int64_t(s.size()));
  return bytes(s.data(), s.size());
}

ContentHash& ContentHash::vec(glm::vec3 v) { return number(v.x).number(v.y).number(v.z); }

ContentHash& ContentHash::floats(std::span<const float> values) {
  integer(std::int64_t(values.size()));
  for (float v : values) integer(std::bit_cast<std::uint32_t>(v));
  return *this;
}

std::string ContentHash::hex() const {
  const XXH128_hash_t h = XXH3_128bits_digest(static_cast<XXH3_state_t*>(state_));
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return buf;
}

std::string hash_text(std::string_view s) { return ContentHash().text(s).hex(); }

}  // namespace duo::suite
