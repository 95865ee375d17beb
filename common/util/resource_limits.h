#pragma once
// Caps checked before anything large is allocated, so an absurd request is a
// clear error (exit 2) and not an out-of-memory kill. Both can be overridden
// from the environment:
//   DUO_MAX_MEMORY_MIB  the estimated memory one render may take, MiB
//                       (default: 80 % of the machine's physical memory)
//   DUO_MAX_TRIANGLES   triangles one scene may hold (default 100,000,000)
// Per-setting caps live with their settings (image side 16384, shadow maps
// by the GL limit, spp 2^20, …).
#include <cstdint>
#include <string>

namespace duo {

// Pixels (or texels) an image may have a side: renders, images read and
// texture maps; larger requests are almost surely mistakes.
inline constexpr int kMaxImageSide = 16384;

std::uint64_t max_memory_bytes();
std::uint64_t max_triangles();

// Throws InputError: "<what> needs about N MiB, above the limit of M MiB (DUO_MAX_MEMORY_MIB)".
void require_memory(const std::string& what, std::uint64_t bytes);
// Throws InputError: "<what>: N triangles, above the limit of M (DUO_MAX_TRIANGLES)".
void require_triangles(const std::string& what, std::uint64_t triangles);

}  // namespace duo
