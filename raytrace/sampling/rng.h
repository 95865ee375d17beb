#pragma once
// The backend's random numbers: a counter-based stream per (pixel, sample index,
// seed). Every camera sample owns a PCG32 generator (O'Neill, "PCG: A Family of
// Simple Fast Space-Efficient Statistically Good Algorithms for Random Number
// Generation", 2014) whose state and stream are a SplitMix64 hash of its key, so a
// sample's numbers depend on nothing but that key: images are bit-identical for
// any thread count and tile order, and one pixel can be re-rendered alone.
#include <cstdint>

#include <glm/glm.hpp>

namespace duo::raytrace {

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mixer.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  // A placeholder (scratch arrays); assign a keyed stream before drawing from it.
  Rng() : state_(0), increment_(1) {}
  // The stream of camera sample `sample` of pixel (x, y) under `seed`.
  Rng(std::uint32_t x, std::uint32_t y, std::uint32_t sample, std::uint32_t seed) {
    const std::uint64_t key = mix64(mix64((std::uint64_t(x) << 32) | y) ^ ((std::uint64_t(sample) << 32) | seed));
    increment_ = (mix64(key ^ 0xDA3E39CB94B95BDBull) << 1) | 1u;  // any odd stream selector
    state_ = 0;
    next_u32();
    state_ += key;
    next_u32();
  }

  std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + increment_;
    const auto xorshifted = std::uint32_t(((old >> 18u) ^ old) >> 27u);
    const auto rot = std::uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1): 24 random mantissa bits, so never 1.
  float uniform() { return float(next_u32() >> 8) * 0x1p-24f; }
  glm::vec2 uniform2() {
    const float a = uniform();
    return {a, uniform()};
  }

 private:
  std::uint64_t state_, increment_;
};

}  // namespace duo::raytrace
