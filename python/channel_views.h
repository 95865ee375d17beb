#pragma once
// A Result's channels as NumPy arrays that view the image's own memory
// (interleaved float32, row 0 at the top): a channel by its EXR name, H×W
// ("depth", "objectid", "visibility.sun", "normal.X"), or a group of three
// consecutive channels, H×W×3: "beauty" (R, G, B) and every P whose P.X,
// P.Y, P.Z or P.R, P.G, P.B follow each other ("normal", "albedo",
// "reflection"). The array's base is the Result, which so outlives it.
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "common/image/image.h"

namespace duo::python {

// Throws InputError naming the channels there are for a name that is none.
pybind11::array channel_view(const pybind11::object& owner, Image& image, const std::string& name);
bool has_view(const Image& image, const std::string& name);
std::vector<std::string> view_names(const Image& image);  // the groups, then every channel

}  // namespace duo::python
