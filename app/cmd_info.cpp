// duorender info: what this build runs on. The OpenGL context (the EGL display
// it was made on and the GL renderer string: llvmpipe here, the GPU's name on
// a GPU machine), or every attempt that failed; the Embree version and thread
// count; the CPU's thread count. Exit 0 when both backends can run, 3 when one
// cannot (the other is still described).
#include <cstdio>
#include <thread>

#include "app/commands.h"
#include "common/util/error.h"
#include "raster/render_device.h"
#include "raytrace/embree/device.h"

#ifndef DUO_VERSION
#define DUO_VERSION "unknown"
#endif

namespace duo::app {
namespace {

int run_info() {
  std::printf("duorender %s\n", DUO_VERSION);
  std::printf("CPU: %u hardware threads\n", std::thread::hardware_concurrency());
  int failed = 0;
  try {
    raster::RenderDevice& device = raster::RenderDevice::get();
    const raster::RenderDevice::Session session(device);
    std::printf("OpenGL: %s\n  display: %s\n", device.context().renderer().c_str(),
                device.context().display_description().c_str());
  } catch (const RuntimeFailure& e) {
    std::printf("OpenGL: unavailable: %s\n", e.what());
    ++failed;
  }
  try {
    const raytrace::embree::Device device;
    std::printf("Embree: %s\n", device.version().c_str());
  } catch (const RuntimeFailure& e) {
    std::printf("Embree: unavailable: %s\n", e.what());
    ++failed;
  }
  return failed ? RuntimeFailure::exit_code : 0;
}

}  // namespace

Subcommand add_info_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("info", "Describe the OpenGL device, Embree and the CPU this build runs on");
  return {cmd, [] { return run_info(); }};
}

}  // namespace duo::app
