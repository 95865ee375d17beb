#pragma once
// `duorender serve`'s HTTP server (Debian's cpp-httplib) over an Explorer:
//   GET  /                   the page (serve/explorer.html: self-contained, no CDN)
//   GET  /api/scenes         Explorer::scenes
//   GET  /api/controls?scene=ID
//   POST /api/view           {scene, set: {KEY: VALUE}, orbit_deg, show} → the view (409: superseded)
//   POST /api/save           → {folder}: the last view saved (Explorer::save)
//   GET  /files/NAME         a regular file of the served folder (safe_file)
// It listens on 127.0.0.1 unless another address is asked for with
// allow_remote; every request body is at most kMaxRequestBytes; SIGINT and
// SIGTERM stop it cleanly.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "serve/explorer.h"

namespace duo::serve {

inline constexpr std::size_t kMaxRequestBytes = 64 * 1024;

struct ServeOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;            // 0: any free port
  bool allow_remote = false;  // required for a bind address other than loopback
};

// The file `name` (a request's path below /files/) within `folder`: no
// absolute path, no `..` or empty component, no link anywhere on the way,
// a regular file at the end; nullopt otherwise.
std::optional<std::filesystem::path> safe_file(const std::filesystem::path& folder, const std::string& name);

// Throws InputError for a non-loopback bind without allow_remote (before
// anything is bound), RuntimeFailure when the port cannot be bound. Calls
// `listening(port)` once bound, then serves until stop_serving() or a
// SIGINT/SIGTERM (blocked in every thread by the caller: see cmd_serve.cpp).
void serve(Explorer& explorer, const ServeOptions& options, const std::function<void(int port)>& listening);
void stop_serving();

// Whether `address` is a loopback address (127.0.0.0/8, ::1, localhost).
bool is_loopback(const std::string& address);

}  // namespace duo::serve
