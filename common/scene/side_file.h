#pragma once
// Reading a file that a scene names (an OBJ; a glTF, its buffers and its
// images) without trusting it. Only a regular file is read: a FIFO blocks the
// reader until someone writes to it, a device may never end, a directory has
// no bytes. Its size, checked against DUO_MAX_MEMORY_MIB before a byte is
// read, is the memory the read takes. Both are checked on the open descriptor
// (opened non-blocking, so opening a FIFO returns at once), not by a stat of
// the path that a swap could outdate.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <vector>

namespace duo {

// The whole of `path`. `held`: bytes the same load already holds (other files
// of one glTF), counted with this file against the cap. `on_read`, when given,
// sees the bytes read so far after each block (1 MiB) and may throw to stop
// the read there: the OBJ loader counts triangles as the file arrives.
// Throws InputError naming the path: "<path>: no such file", "<path>: a FIFO,
// not a regular file", "<path> needs about N MiB, above the limit of M MiB
// (DUO_MAX_MEMORY_MIB)", or the system's reason.
std::vector<unsigned char> read_side_file(const std::filesystem::path& path, std::uint64_t held = 0,
                                          const std::function<void(std::span<const unsigned char>)>& on_read = {});

}  // namespace duo
