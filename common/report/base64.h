#pragma once
// Base64 (RFC 4648 §4: the standard alphabet, '=' padding, no line breaks): how
// the HTML report embeds its PNGs as data: URIs.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace duo {

std::string base64_encode(std::span<const std::uint8_t> bytes);

// The inverse of base64_encode. Throws InputError on a character outside the
// alphabet, a length that is not a multiple of 4, or misplaced padding.
std::vector<std::uint8_t> base64_decode(std::string_view text);

}  // namespace duo
