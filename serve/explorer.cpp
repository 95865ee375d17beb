#include "serve/explorer.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "common/image/image_io.h"
#include "common/image/rgb8_image.h"
#include "common/metrics/comparison.h"
#include "common/render/render_record.h"
#include "common/report/base64.h"
#include "common/report/comparison_page.h"
#include "common/report/comparison_report.h"
#include "common/report/png_codec.h"
#include "common/scene/scene_loader.h"
#include "common/util/atomic_file.h"
#include "common/util/cancellation.h"
#include "common/util/error.h"
#include "common/util/settings.h"
#include "raster/raster_settings.h"
#include "suite/backend.h"
#include "suite/scene_hash.h"

namespace duo::serve {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr std::size_t kCachedReferences = 32;
constexpr const char* kBundled = "bundled:";

std::vector<fs::path> scene_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A channel in [0, 1] as grey (a light's visibility).
Rgb8Image grey(const Image& image, const std::string& channel) {
  const int c = image.channel(channel);
  Rgb8Image out{image.width(), image.height(), std::vector<std::uint8_t>(std::size_t(image.width()) * image.height() * 3)};
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const auto v = std::uint8_t(std::lround(std::clamp(image.at(x, y, c), 0.0f, 1.0f) * 255.0f));
      std::uint8_t* p = out.pixel(x, y);
      p[0] = p[1] = p[2] = v;
    }
  return out;
}

Rgb8Image shown(const Image& image, const std::string& show) {
  if (show == "beauty") return tonemapped_beauty(image);
  if (show.rfind("visibility.", 0) == 0 && image.has_channel(show)) return grey(image, show);
  throw InputError("show=" + show + ": expected beauty or visibility.<light>");
}

// A --set value as the command line takes it: strings bare, the rest as JSON.
std::string set_text(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string quoted(const std::string& s) {
  if (s.find_first_of(" \t\"'$`\\[]{}*?;&|<>()") == std::string::npos) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The camera turned by `deg` about the vertical through its look_at.
glm::vec3 orbited(const Camera& camera, double deg) {
  const double a = deg * 3.14159265358979323846 / 180.0;
  const glm::dvec3 d = glm::dvec3(camera.position) - glm::dvec3(camera.look_at);
  const glm::dvec3 turned(std::cos(a) * d.x + std::sin(a) * d.z, d.y, -std::sin(a) * d.x + std::cos(a) * d.z);
  return glm::vec3(glm::dvec3(camera.look_at) + turned);
}

Json spec_json(const SettingSpec& s) {
  static const char* const types[] = {"integer", "real", "flag", "name", "reals", "text", "custom"};
  Json j = {{"key", s.key}, {"type", types[int(s.type)]}, {"default", s.fallback}, {"unit", s.unit}, {"doc", s.doc}};
  if (std::isfinite(s.lo)) j["lo"] = s.lo;
  if (std::isfinite(s.hi)) j["hi"] = s.hi;
  if (!s.names.empty()) j["names"] = s.names;
  if (!s.accepts.empty()) j["accepts"] = s.accepts;
  return j;
}

}  // namespace

Explorer::Explorer(const fs::path& folder_or_scene) : saves_root_(fs::current_path() / "explorer-saves") {
  if (fs::is_regular_file(folder_or_scene)) {
    folder_ = fs::canonical(folder_or_scene).parent_path();
    first_scene_ = folder_or_scene.filename().string();
  } else if (fs::is_directory(folder_or_scene)) {
    folder_ = fs::canonical(folder_or_scene);
  } else {
    throw InputError(folder_or_scene.string() + ": neither a scene file nor a folder");
  }
}

Json Explorer::scenes() const {
  Json out = Json::array();
  const auto add = [&](const fs::path& file, bool bundled) {
    try {
      const Scene scene = load_scene(file);
      out.push_back({{"id", (bundled ? kBundled : "") + file.filename().string()},
                     {"name", file.stem().string()}, {"purpose", scene.purpose}, {"bundled", bundled}});
    } catch (const InputError&) {
      // a file that does not load is not offered (duorender scenes names its error)
    }
  };
  for (const fs::path& f : scene_files(folder_)) add(f, false);
  if (fs::weakly_canonical(DUO_SCENES_DIR) != folder_)
    for (const fs::path& f : scene_files(DUO_SCENES_DIR)) add(f, true);
  if (!first_scene_.empty())  // the scene given on the command line comes first
    std::stable_partition(out.begin(), out.end(), [&](const Json& s) { return s["id"] == first_scene_; });
  return out;
}

// An id names a file scenes() lists: a bare file name in the folder or the
// bundled scenes, never a path.
fs::path Explorer::resolve(const std::string& id) const {
  const bool bundled = id.rfind(kBundled, 0) == 0;
  const std::string name = bundled ? id.substr(std::string(kBundled).size()) : id;
  if (name.empty() || name.find_first_of("/\\") != std::string::npos || name == "." || name == ".." ||
      fs::path(name).extension() != ".json")
    throw InputError("scene '" + id + "': not a scene of this explorer");
  fs::path file = (bundled ? fs::path(DUO_SCENES_DIR) : folder_) / name;
  if (!fs::is_regular_file(fs::symlink_status(file))) throw InputError("scene '" + id + "': no such scene file");
  return file;
}

Json Explorer::controls(const std::string& id) const {
  const Scene scene = load_scene(resolve(id));
  Json lights = Json::array();
  for (const Light& l : scene.lights) {
    if (l.type != LightType::Directional) continue;
    const glm::vec3 towards = -glm::normalize(l.direction);
    lights.push_back({{"name", l.name},
                      {"elevation_deg", glm::degrees(std::asin(std::clamp(towards.y, -1.0f, 1.0f)))},
                      {"azimuth_deg", glm::degrees(std::atan2(towards.z, towards.x))}});
  }
  Json groups = Json::array();
  for (const SettingGroup& g : raster::setting_groups()) {
    if (g.title.rfind("shadow", 0) != 0) continue;
    Json settings = Json::array();
    for (const SettingSpec& s : g.settings) settings.push_back(spec_json(s));
    groups.push_back({{"title", g.title}, {"summary", g.summary}, {"settings", settings}});
  }
  return {{"scene", id},
          {"width", scene.camera.width},
          {"height", scene.camera.height},
          {"lights", lights},
          {"groups", groups}};
}

ViewResult Explorer::view(const ViewRequest& request) {
  const std::uint64_t mine = ++generation_;
  request_cancel();  // the view in flight, if any, gives way
  const std::lock_guard<std::mutex> lock(render_);
  if (mine != generation_) return {.superseded = true, .json = {}};
  clear_cancel();

  const fs::path file = resolve(request.scene);
  std::vector<SceneOverride> overrides;
  Settings settings;
  Json sets = Json::object();
  for (const auto& [key, value] : request.set.items()) {
    if (value.is_object() || value.is_null()) throw InputError("set " + key + ": expected a number, string, boolean or list");
    sets[key] = value;
    if (is_scene_key(key)) overrides.push_back({key, value.dump()});
    else settings.set(key, value);
  }
  if (request.orbit_deg != 0.0) {
    if (!std::isfinite(request.orbit_deg)) throw InputError("orbit_deg: expected a finite number of degrees");
    const glm::vec3 p = orbited(load_scene(file, overrides).camera, request.orbit_deg);
    const Json position = {p.x, p.y, p.z};
    sets["camera.position"] = position;
    overrides.push_back({"camera.position", position.dump()});
  }
  const Scene scene = load_scene(file, overrides);

  try {
    RenderResult raster = suite::render_with("raster", scene, settings, {.progress = false});
    record_render(raster, "raster", file.string(), scene, -1, 0.0);
    double raster_ms = 0.0;  // the frame's passes, as the suite counts them: no set-up, no readback
    for (const PassTime& p : raster.passes)
      if (!p.name.ends_with("_setup") && p.name != "readback") raster_ms += p.ms;

    // The reference: cached by the posed scene's content.
    const std::string key = suite::scene_hash(scene);
    auto cached = std::find_if(references_.begin(), references_.end(), [&](const auto& r) { return r.first == key; });
    double reference_ms = 0.0;
    const bool hit = cached != references_.end();
    if (hit) {
      references_.splice(references_.end(), references_, cached);  // the newest now
    } else {
      Settings none;
      RenderResult reference = suite::render_with("raytrace", scene, none, {.progress = false});
      record_render(reference, "raytrace", file.string(), scene, -1, 0.0);
      reference_ms = reference.total_ms;
      references_.emplace_back(key, std::move(reference.image));
      if (references_.size() > kCachedReferences) references_.pop_front();
    }
    const Image& reference = references_.back().second;

    // The numbers the page shows: FLIP and the shadow analysis, nothing else computed.
    CompareOptions shown_metrics;
    shown_metrics.metrics = MetricSelection::parse("flip,shadow");
    const Comparison c = compare_images(reference, raster.image, shown_metrics);
    Json comparison = comparison_json(c, reference, raster.image);
    Json numbers = {{"flip", comparison["beauty"].value("flip", 0.0)}};
    if (comparison.contains("shadow"))
      for (const auto& [light, s] : comparison["shadow"].items())
        numbers["lights"][light] = {{"acne_rate", s["acne_rate"]},           {"leak_rate", s["leak_rate"]},
                                    {"lit_deficit", s["lit_deficit"]},       {"boundary_p50_px", s["boundary_p50_px"]},
                                    {"boundary_p95_px", s["boundary_p95_px"]}};
    std::string command = "duorender render " + quoted(file.string()) + " --backend raster";
    for (const auto& [k, v] : sets.items()) command += " --set " + quoted(k + "=" + set_text(v));
    std::string reference_command = "duorender render " + quoted(file.string()) + " --backend raytrace";
    for (const auto& [k, v] : sets.items())
      if (is_scene_key(k)) reference_command += " --set " + quoted(k + "=" + set_text(v));
    const std::vector<std::uint8_t> flip = flip_heatmap_png(c);
    ViewResult out;
    out.json = {{"raster", png_data_uri(shown(raster.image, request.show))},
                {"reference", png_data_uri(shown(reference, request.show))},
                {"flip", "data:image/png;base64," + base64_encode(flip)},
                {"numbers", numbers},
                {"costs", {{"raster_ms", raster_ms}, {"reference_ms", reference_ms}, {"reference_cached", hit}}},
                {"command", command + " -o raster.exr"},
                {"reference_command", reference_command + " -o reference.exr"},
                {"shadow", raster.image.metadata["raster.shadow"]},
                {"set", sets}};
    last_ = Last{std::move(raster.image), reference, std::move(comparison)};
    return out;
  } catch (const Cancelled&) {
    return {.superseded = true, .json = {}};
  }
}

fs::path Explorer::save() {
  const std::lock_guard<std::mutex> lock(render_);
  if (!last_) throw InputError("save: there is no view yet");
  fs::path dir;
  do dir = saves_root_ / std::to_string(++saves_);
  while (fs::exists(dir));
  fs::create_directories(dir);
  write_image(last_->raster, dir / "raster.exr");
  write_image(last_->reference, dir / "reference.exr");
  write_text_atomically(dir / "compare.json", last_->comparison.dump(2) + "\n");
  return dir;
}

}  // namespace duo::serve
