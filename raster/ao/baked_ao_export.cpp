#include "raster/ao/baked_ao_export.h"

#include <array>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/util/error.h"

namespace duo::raster {

void write_baked_ao_points(const std::filesystem::path& path, const std::string& technique,
                           const std::vector<BakedAoPoint>& points) {
  nlohmann::json list = nlohmann::json::array();
  for (const BakedAoPoint& q : points)
    list.push_back({{"p", {q.position.x, q.position.y, q.position.z}}, {"n", {q.normal.x, q.normal.y, q.normal.z}}, {"ao", q.ao}});
  std::ofstream out(path);
  out << nlohmann::json{{"technique", technique}, {"points", std::move(list)}}.dump() << "\n";
  if (!out) throw RuntimeFailure("--set ao.export=" + path.string() + ": cannot write the file");
}

std::vector<BakedAoPoint> read_baked_ao_points(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read the baked AO export");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    std::vector<BakedAoPoint> points;
    for (const nlohmann::json& q : j.at("points")) {
      const auto p = q.at("p").get<std::array<float, 3>>(), n = q.at("n").get<std::array<float, 3>>();
      points.push_back({{p[0], p[1], p[2]}, {n[0], n[1], n[2]}, q.at("ao").get<float>()});
    }
    return points;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not a baked AO export (" + e.what() + ")");
  }
}

}  // namespace duo::raster
