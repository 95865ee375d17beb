// The Python module `duorender` (pybind11): scenes, renders and comparisons
// in the CLI's words, for studies in scripts and notebooks.
//
//   scene = duorender.load_scene("scenes/acne-grazing.json", set={"camera.width": 256})
//   result = duorender.render(scene, backend="raster", settings={"shadow.bias": "none"})
//   result["beauty"]            H×W×3 float32, a view of the render's memory
//   result.passes               {"gbuffer": 1.2, …} ms
//   result.write("x.exr")       the file `duorender render` writes
//   duorender.compare(reference, result)   compare.json's dictionary
//   duorender.read_image("x.exr")          a file's channels, as a Result's
//
// Bad input raises duorender.InputError with the CLI's message (file and
// JSON path). A render runs on a thread of its own with the GIL released;
// Ctrl-C cancels it (common/util/cancellation.h) and raises
// KeyboardInterrupt, nothing returned or written.
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "common/image/image_io.h"
#include "common/metrics/comparison.h"
#include "common/render/render_record.h"
#include "common/report/comparison_report.h"
#include "common/scene/scene_loader.h"
#include "common/util/atomic_file.h"
#include "common/util/cancellation.h"
#include "common/util/error.h"
#include "common/util/settings.h"
#include "python/channel_views.h"
#include "suite/backend.h"

namespace py = pybind11;

namespace duo::python {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Python values through the json module, exactly as a JSON document holds them.
Json to_json(py::handle value, const std::string& what) {
  try {
    return Json::parse(py::module_::import("json").attr("dumps")(value, py::arg("allow_nan") = false).cast<std::string>());
  } catch (const py::error_already_set&) {
    throw InputError(what + ": not a JSON value (a number, string, boolean or list of them)");
  }
}
py::object to_python(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

struct PyScene {
  std::shared_ptr<const Scene> scene;
  std::string path;
  int frame = -1;
};

struct PyResult {
  RenderResult result;
  std::string backend;
  Json settings;
  std::shared_ptr<const Scene> scene;
  std::string scene_path;
  int frame = -1;
};

// A str or os.PathLike as a path string.
std::string path_of(const py::object& path) { return py::str(py::module_::import("os").attr("fspath")(path)); }

PyScene load(const py::object& path_like, const py::object& set, int frame) {
  const fs::path path = path_of(path_like);
  std::vector<SceneOverride> overrides;
  if (!set.is_none())
    for (const auto& [key, value] : set.cast<py::dict>()) {
      const std::string k = py::str(key);
      if (!is_scene_key(k))
        throw InputError("load_scene(set=…): " + k + " is a renderer setting: give it to render(settings=…)");
      overrides.push_back({k, to_json(value, "load_scene(set=…): " + k).dump()});
    }
  return {std::make_shared<const Scene>(load_scene(path, overrides, frame)), path.string(), frame};
}

// Runs `work` on a thread of its own with the GIL released, checking for
// signals every 50 ms: a KeyboardInterrupt cancels the render and is raised
// once the worker has stopped.
RenderResult run_released(const std::function<RenderResult()>& work) {
  clear_cancel();
  RenderResult out;
  std::exception_ptr failure;
  bool done = false, interrupted = false;
  std::mutex mutex;
  std::condition_variable finished;
  {
    py::gil_scoped_release released;
    std::thread worker([&] {
      try {
        out = work();
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      if (interrupted) continue;
      const py::gil_scoped_acquire held;
      if (PyErr_CheckSignals() != 0) {
        PyErr_Clear();
        interrupted = true;
        request_cancel();
      }
    }
    lock.unlock();
    worker.join();
  }
  clear_cancel();
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

py::object render(const PyScene& scene, const std::string& backend, const py::object& spp, int threads,
                  const py::object& settings) {
  if (!suite::is_backend(backend))
    throw InputError("render: unknown backend '" + backend + "' (raster or " + suite::ray_traced_backends() + ")");
  Settings s;
  Json given = Json::object();
  if (!settings.is_none())
    for (const auto& [key, value] : settings.cast<py::dict>()) {
      const std::string k = py::str(key);
      if (is_scene_key(k)) throw InputError("render(settings=…): " + k + " is a scene value: give it to load_scene(set=…)");
      given[k] = to_json(value, "render(settings=…): " + k);
      s.set(k, given[k]);
    }
  if (!spp.is_none()) {
    given["spp"] = spp.cast<int>();
    s.set("spp", given["spp"]);
  }
  // llvmpipe reads its thread count when the process's one context is made.
  if (backend == "raster" && threads > 0) ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
  auto result = std::make_unique<PyResult>();
  result->result = run_released([&] {
    return suite::render_with(backend, *scene.scene, s, {.threads = threads, .progress = false});
  });
  result->backend = backend;
  result->settings = given;
  result->scene = scene.scene;
  result->scene_path = scene.path;
  result->frame = scene.frame;
  record_render(result->result, backend, scene.path, *scene.scene, scene.frame,
                scene.frame >= 0 ? scene_frame_rate(scene.path) : 0.0);
  return py::cast(std::move(result));
}

// compare(reference, test): each a Result or an image's path.
const Image& image_of(const py::object& o, Image& storage, std::string& name) {
  if (py::isinstance<PyResult>(o)) {
    name = "<result>";
    return o.cast<const PyResult&>().result.image;
  }
  name = path_of(o);
  storage = read_image(name);
  return storage;
}

py::object compare(const py::object& reference, const py::object& test, const py::object& metrics, const std::string& mask) {
  Image ref_storage, test_storage;
  std::string ref_name, test_name;
  const Image& ref = image_of(reference, ref_storage, ref_name);
  const Image& tst = image_of(test, test_storage, test_name);
  std::string names;
  if (!metrics.is_none())
    for (const py::handle m : metrics) names += (names.empty() ? "" : ",") + py::str(m).cast<std::string>();
  const CompareOptions options{MaskSpec::parse(mask), 67.02, MetricSelection::parse(names.empty() ? "all" : names)};
  try {
    return to_python(comparison_json(compare_images(ref, tst, options), ref, tst));
  } catch (const InputError& e) {
    throw InputError(ref_name + " vs " + test_name + ": " + e.what());
  }
}

// An image file as a Result: its channels and metadata, no passes.
py::object read_result(const py::object& path) {
  auto result = std::make_unique<PyResult>();
  result->scene_path = path_of(path);
  result->result.image = read_image(result->scene_path);
  const auto backend = result->result.image.metadata.find("backend");
  if (backend != result->result.image.metadata.end()) result->backend = backend->second;
  result->settings = Json::object();
  return py::cast(std::move(result));
}

py::list bundled_scenes() {
  py::list out;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(DUO_SCENES_DIR))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const Scene scene = load_scene(file);
    out.append(py::dict(py::arg("name") = file.stem().string(), py::arg("path") = file.string(),
                        py::arg("purpose") = scene.purpose, py::arg("exercises") = scene.exercises));
  }
  return out;
}

}  // namespace
}  // namespace duo::python

PYBIND11_MODULE(duorender, m) {
  using namespace duo;
  using namespace duo::python;
  m.doc() = "duorender: an OpenGL rasterizer and an Embree ray tracer on one scene, and the numbers between them";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  // pybind11's translators are void(*)(std::exception_ptr): taken by value.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const RuntimeFailure& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<PyScene>(m, "Scene", "A loaded scene: validated, flattened, with its overrides applied")
      .def_readonly("path", &PyScene::path)
      .def_readonly("frame", &PyScene::frame)
      .def_property_readonly("width", [](const PyScene& s) { return s.scene->camera.width; })
      .def_property_readonly("height", [](const PyScene& s) { return s.scene->camera.height; })
      .def_property_readonly("frames", [](const PyScene& s) { return scene_frame_count(s.path); })
      .def_property_readonly("lights", [](const PyScene& s) {
        std::vector<std::string> names;
        for (const Light& l : s.scene->lights) names.push_back(l.name);
        return names;
      })
      .def_property_readonly("purpose", [](const PyScene& s) { return s.scene->purpose; })
      .def_property_readonly("warnings", [](const PyScene& s) { return s.scene->warnings; })
      .def("__repr__", [](const PyScene& s) {
        return "<duorender.Scene " + s.path + " " + std::to_string(s.scene->camera.width) + "x" +
               std::to_string(s.scene->camera.height) + (s.frame >= 0 ? " frame " + std::to_string(s.frame) : "") + ">";
      });

  py::class_<PyResult>(m, "Result", "A render: its channels as NumPy views of its memory, its pass times and settings")
      .def("__getitem__", [](const py::object& self, const std::string& name) { return channel_view(self, self.cast<PyResult&>().result.image, name); },
           py::arg("name"), "A channel (\"depth\", \"visibility.sun\") H×W, or a group (\"beauty\", \"normal\", \"albedo\") H×W×3")
      .def("__contains__", [](const PyResult& r, const std::string& name) { return has_view(r.result.image, name); })
      .def("keys", [](const PyResult& r) { return view_names(r.result.image); })
      .def_property_readonly("channels", [](const PyResult& r) { return r.result.image.channels(); })
      .def_property_readonly("width", [](const PyResult& r) { return r.result.image.width(); })
      .def_property_readonly("height", [](const PyResult& r) { return r.result.image.height(); })
      .def_property_readonly("passes", [](const PyResult& r) {
        py::dict d;
        for (const PassTime& p : r.result.passes) d[py::str(p.name)] = p.ms;
        return d;
      }, "Every pass's time, ms, in execution order")
      .def_property_readonly("total_ms", [](const PyResult& r) { return r.result.total_ms; })
      .def_property_readonly("device", [](const PyResult& r) { return r.result.device; })
      .def_property_readonly("backend", [](const PyResult& r) { return r.backend; })
      .def_property_readonly("settings", [](const PyResult& r) { return to_python(r.settings); })
      .def_property_readonly("metadata", [](const PyResult& r) { return r.result.image.metadata; })
      .def("write", [](const PyResult& r, const py::object& path) {
        const std::string file = path_of(path);
        const std::string ext = fs::path(file).extension().string();
        if (ext != ".exr" && ext != ".png") throw InputError(file + ": output must end in .exr or .png");
        const fs::path inputs[] = {r.scene_path};
        prepare_output(file, inputs);
        write_image(r.result.image, file);
      }, py::arg("path"), "Writes the file `duorender render -o PATH` writes (.exr: every channel; .png: the beauty)");

  m.def("load_scene", &load, py::arg("path"), py::arg("set") = py::none(), py::arg("frame") = -1,
        "Loads a scene file (duorender-scene JSON, .gltf or .glb) with scene values overridden as --set does;\n"
        "frame >= 0: posed by its animation at that frame");
  m.def("render", &render, py::arg("scene"), py::arg("backend") = "raster", py::arg("spp") = py::none(),
        py::arg("threads") = 0, py::arg("settings") = py::none(),
        "Renders with the rasterizer or an integrator (raytrace, ao, pathtrace); settings as --set takes them");
  m.def("compare", &compare, py::arg("reference"), py::arg("test"), py::arg("metrics") = py::none(),
        py::arg("mask") = "auto", "compare.json's dictionary for two Results or image paths");
  m.def("settings", [](const py::object& backend) {
        return to_python(suite::settings_listing(backend.is_none() ? "" : backend.cast<std::string>()));
      }, py::arg("backend") = py::none(), "The registered settings, as `duorender settings --json` lists them");
  m.def("read_image", &read_result, py::arg("path"), "An EXR or PNG as a Result (its channels and metadata; no passes)");
  m.def("scenes", &bundled_scenes, "The bundled scenes: name, path, purpose, exercises");
}
