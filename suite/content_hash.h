#pragma once
// Content hashes for the suite: 128-bit XXH3 (Debian's libxxhash, header only),
// printed as 32 hex digits. They name jobs, cached references and manifests:
// equal content, equal name, on every machine (the bytes hashed are defined
// here, never a struct's memory with its padding).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace duo::suite {

class ContentHash {
 public:
  ContentHash();
  ~ContentHash();
  ContentHash(const ContentHash&) = delete;
  ContentHash& operator=(const ContentHash&) = delete;

  ContentHash& bytes(const void* data, std::size_t size);
  ContentHash& text(std::string_view s);  // its length, then its bytes: "ab"+"c" ≠ "a"+"bc"
  ContentHash& number(double x);          // as IEEE-754 double bits (−0 and 0 differ; one NaN)
  ContentHash& integer(std::int64_t x);
  ContentHash& vec(glm::vec3 v);
  ContentHash& floats(std::span<const float> values);
  std::string hex() const;  // 32 lowercase hex digits

 private:
  void* state_;  // XXH3_state_t
};

std::string hash_text(std::string_view s);  // ContentHash().text(s).hex()

}  // namespace duo::suite
