#include "python/channel_views.h"

#include <optional>

#include "common/util/error.h"

namespace py = pybind11;

namespace duo::python {
namespace {

// The first of three consecutive channels that make up group `name`.
std::optional<int> group_start(const Image& image, const std::string& name) {
  const std::vector<std::string>& c = image.channels();
  const auto consecutive = [&](const std::string& a, const std::string& b, const std::string& d) -> std::optional<int> {
    for (std::size_t i = 0; i + 2 < c.size(); ++i)
      if (c[i] == a && c[i + 1] == b && c[i + 2] == d) return int(i);
    return std::nullopt;
  };
  if (name == "beauty") return consecutive("R", "G", "B");
  if (auto xyz = consecutive(name + ".X", name + ".Y", name + ".Z")) return xyz;
  return consecutive(name + ".R", name + ".G", name + ".B");
}

std::vector<std::string> groups(const Image& image) {
  std::vector<std::string> out;
  if (group_start(image, "beauty")) out.push_back("beauty");
  for (const std::string& c : image.channels()) {
    const auto dot = c.rfind('.');
    if (dot == std::string::npos || (c.substr(dot) != ".X" && c.substr(dot) != ".R")) continue;
    const std::string group = c.substr(0, dot);
    if (group_start(image, group)) out.push_back(group);
  }
  return out;
}

}  // namespace

bool has_view(const Image& image, const std::string& name) {
  return image.has_channel(name) || group_start(image, name).has_value();
}

std::vector<std::string> view_names(const Image& image) {
  std::vector<std::string> out = groups(image);
  for (const std::string& c : image.channels()) out.push_back(c);
  return out;
}

py::array channel_view(const py::object& owner, Image& image, const std::string& name) {
  const auto h = py::ssize_t(image.height()), w = py::ssize_t(image.width());
  const auto pixel = py::ssize_t(image.channels().size() * sizeof(float)), row = w * pixel;
  float* base = image.data().data();
  if (image.has_channel(name))
    return py::array(py::dtype::of<float>(), {h, w}, {row, pixel}, base + image.channel(name), owner);
  if (const std::optional<int> first = group_start(image, name))
    return py::array(py::dtype::of<float>(), {h, w, py::ssize_t(3)}, {row, pixel, py::ssize_t(sizeof(float))}, base + *first,
                     owner);
  std::string names;
  for (const std::string& n : view_names(image)) names += (names.empty() ? "" : ", ") + n;
  throw InputError("no channel '" + name + "' in this render (it has " + names + ")");
}

}  // namespace duo::python
