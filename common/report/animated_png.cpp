#include "common/report/animated_png.h"

#include <cmath>
#include <string>
#include <string_view>

#include <zlib.h>

#include "common/report/png_codec.h"
#include "common/util/error.h"

namespace duo {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Chunk {
  std::string type;
  Bytes data;
};

std::uint32_t big_endian(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

void put32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
}
void put16(Bytes& out, std::uint16_t v) {
  out.push_back(std::uint8_t(v >> 8));
  out.push_back(std::uint8_t(v));
}

// The chunks of a PNG that encode_png made (so well-formed; checked anyway).
std::vector<Chunk> chunks_of(const Bytes& png) {
  std::vector<Chunk> out;
  std::size_t at = 8;  // the signature
  while (at + 12 <= png.size()) {
    const std::uint32_t length = big_endian(&png[at]);
    if (at + 12 + length > png.size()) break;
    out.push_back({std::string(reinterpret_cast<const char*>(&png[at + 4]), 4),
                   Bytes(png.begin() + std::ptrdiff_t(at + 8), png.begin() + std::ptrdiff_t(at + 8 + length))});
    at += 12 + length;
  }
  if (out.empty() || out.front().type != "IHDR" || out.back().type != "IEND")
    throw RuntimeFailure("the PNG encoder's output has no IHDR or IEND chunk");
  return out;
}

// A chunk: length, type, data, and the CRC-32 of type and data (§5.3).
void put_chunk(Bytes& out, std::string_view type, const Bytes& data) {
  put32(out, std::uint32_t(data.size()));
  const std::size_t crc_from = out.size();
  out.insert(out.end(), type.begin(), type.end());
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), &out[crc_from], uInt(out.size() - crc_from));
  put32(out, std::uint32_t(crc));
}

// fcTL: the frame covers the whole canvas, is shown for delay_num /
// delay_den seconds, then left as it is (dispose APNG_DISPOSE_OP_NONE) and
// replaced whole by the next (blend APNG_BLEND_OP_SOURCE).
Bytes frame_control(std::uint32_t sequence, const Rgb8Image& frame, std::uint16_t delay_num, std::uint16_t delay_den) {
  Bytes d;
  put32(d, sequence);
  put32(d, std::uint32_t(frame.width));
  put32(d, std::uint32_t(frame.height));
  put32(d, 0);  // x offset
  put32(d, 0);  // y offset
  put16(d, delay_num);
  put16(d, delay_den);
  d.push_back(0);  // dispose_op
  d.push_back(0);  // blend_op
  return d;
}

}  // namespace

std::vector<std::uint8_t> encode_animated_png(const std::vector<Rgb8Image>& frames, double fps) {
  if (frames.empty()) throw InputError("an animated PNG needs at least one frame");
  if (!(fps > 0.0 && fps <= 1000.0)) throw InputError("an animated PNG's frame rate must be in (0, 1000] frames/s");
  for (const Rgb8Image& f : frames)
    if (f.width != frames[0].width || f.height != frames[0].height)
      throw InputError("the frames of an animated PNG differ in size");
  // The delay as a fraction: 1/fps for a whole rate, else in milliseconds.
  const bool whole = std::abs(fps - std::round(fps)) < 1e-9;
  const auto delay_num = std::uint16_t(whole ? 1 : std::lround(1000.0 / fps));
  const auto delay_den = std::uint16_t(whole ? std::lround(fps) : 1000);

  Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::uint32_t sequence = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::vector<Chunk> chunks = chunks_of(encode_png(frames[i]));
    bool control_written = false;
    for (const Chunk& c : chunks) {
      if (i == 0 && c.type == "IHDR") {
        put_chunk(out, c.type, c.data);
        Bytes animation;
        put32(animation, std::uint32_t(frames.size()));
        put32(animation, 0);  // num_plays: loop forever
        put_chunk(out, "acTL", animation);
        continue;
      }
      if (c.type != "IDAT") {
        // Frame 0's ancillary chunks (sRGB, …) stay before its data; the
        // other frames' repeat them and are dropped with their IHDR and IEND.
        if (i == 0 && c.type != "IEND") put_chunk(out, c.type, c.data);
        continue;
      }
      if (!control_written) {
        put_chunk(out, "fcTL", frame_control(sequence++, frames[i], delay_num, delay_den));
        control_written = true;
      }
      if (i == 0) {
        put_chunk(out, "IDAT", c.data);  // frame 0 is the default image
      } else {
        Bytes data;
        put32(data, sequence++);
        data.insert(data.end(), c.data.begin(), c.data.end());
        put_chunk(out, "fdAT", data);
      }
    }
  }
  put_chunk(out, "IEND", {});
  return out;
}

}  // namespace duo
