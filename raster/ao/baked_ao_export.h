#pragma once
// ao.export=FILE: the baker's results at its own bake points, for comparison
// point for point with raytrace::ambient_occlusion at the same positions and
// normals. JSON:
//   {"technique": "<BakedAoOptions::to_string()>",
//    "points": [{"p": [x, y, z], "n": [x, y, z], "ao": a}, ...]}
// p in world units (the point before the ao.bias offset), n unit, a in [0, 1].
#include <filesystem>
#include <string>
#include <vector>

#include "raster/ao/baked_ao.h"

namespace duo::raster {

// Throws RuntimeFailure naming the file when it cannot be written.
void write_baked_ao_points(const std::filesystem::path& path, const std::string& technique,
                           const std::vector<BakedAoPoint>& points);

// Throws InputError naming the file when it cannot be read or is not such a file.
std::vector<BakedAoPoint> read_baked_ao_points(const std::filesystem::path& path);

}  // namespace duo::raster
