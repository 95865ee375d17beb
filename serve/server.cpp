#include "serve/server.h"

#include <arpa/inet.h>

#include <atomic>
#include <fstream>
#include <iterator>

#include <httplib.h>

#include "common/util/error.h"
#include "explorer_page.h"  // generated: glsl::explorer (serve/explorer.html)

namespace duo::serve {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::atomic<httplib::Server*> running{nullptr};

void reply_json(httplib::Response& res, const Json& j, int status = 200) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

// A request body as a ViewRequest; InputError for anything malformed.
ViewRequest view_request(const std::string& body) {
  const Json j = Json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("the request is not a JSON object");
  ViewRequest r;
  if (!j.contains("scene") || !j["scene"].is_string()) throw InputError("scene: expected a scene id");
  r.scene = j["scene"].get<std::string>();
  if (j.contains("set")) {
    if (!j["set"].is_object()) throw InputError("set: expected an object of KEY: VALUE");
    r.set = j["set"];
  }
  if (j.contains("orbit_deg")) {
    if (!j["orbit_deg"].is_number()) throw InputError("orbit_deg: expected a number");
    r.orbit_deg = j["orbit_deg"].get<double>();
  }
  if (j.contains("show")) {
    if (!j["show"].is_string()) throw InputError("show: expected beauty or visibility.<light>");
    r.show = j["show"].get<std::string>();
  }
  return r;
}

// Runs a handler, answering bad input with 400 and its message.
template <class Body>
void guarded(httplib::Response& res, Body&& body) {
  try {
    body();
  } catch (const InputError& e) {
    reply_json(res, {{"error", e.what()}}, 400);
  } catch (const std::exception& e) {
    reply_json(res, {{"error", e.what()}}, 500);
  }
}

}  // namespace

bool is_loopback(const std::string& address) {
  if (address == "localhost" || address == "::1") return true;
  in_addr a{};
  return inet_pton(AF_INET, address.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127;
}

std::optional<fs::path> safe_file(const fs::path& folder, const std::string& name) {
  if (name.empty() || name.find('\0') != std::string::npos || name.front() == '/') return std::nullopt;
  fs::path at = folder;
  for (const fs::path& part : fs::path(name)) {
    const std::string s = part.string();
    if (s.empty() || s == "." || s == "..") return std::nullopt;
    at /= part;
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(at, ec))) return std::nullopt;
  }
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(at, ec))) return std::nullopt;
  return at;
}

void serve(Explorer& explorer, const ServeOptions& options, const std::function<void(int)>& listening) {
  if (!is_loopback(options.bind) && !options.allow_remote)
    throw InputError("--bind " + options.bind + ": not a loopback address; serving other machines needs --allow-remote "
                     "(the explorer renders whatever is asked of it and has no authentication)");
  httplib::Server server;
  server.set_payload_max_length(kMaxRequestBytes);  // a larger body is refused with 413
  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(glsl::explorer), "text/html; charset=utf-8");
    // Nothing from elsewhere: the page's own script and style, and images it is sent as data.
    res.set_header("Content-Security-Policy",
                   "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:; "
                   "connect-src 'self'");
  });
  server.Get("/api/scenes", [&](const httplib::Request&, httplib::Response& res) {
    guarded(res, [&] { reply_json(res, explorer.scenes()); });
  });
  server.Get("/api/controls", [&](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] { reply_json(res, explorer.controls(req.get_param_value("scene"))); });
  });
  server.Post("/api/view", [&](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const ViewResult v = explorer.view(view_request(req.body));
      if (v.superseded) reply_json(res, {{"superseded", true}}, 409);
      else reply_json(res, v.json);
    });
  });
  server.Post("/api/save", [&](const httplib::Request&, httplib::Response& res) {
    guarded(res, [&] { reply_json(res, {{"folder", explorer.save().string()}}); });
  });
  server.Get(R"(/files/(.+))", [&](const httplib::Request& req, httplib::Response& res) {
    const std::optional<fs::path> file = safe_file(explorer.folder(), req.matches[1].str());
    if (!file) {
      reply_json(res, {{"error", "not a file of the served folder"}}, 404);
      return;
    }
    std::ifstream in(*file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      reply_json(res, {{"error", "unreadable"}}, 404);
      return;
    }
    res.set_content(bytes, "application/octet-stream");
  });

  const int port = options.port == 0 ? server.bind_to_any_port(options.bind) : (server.bind_to_port(options.bind, options.port) ? options.port : -1);
  if (port < 0) throw RuntimeFailure("cannot listen on " + options.bind + ":" + std::to_string(options.port));
  running = &server;
  listening(port);
  server.listen_after_bind();
  running = nullptr;
}

void stop_serving() {
  if (httplib::Server* s = running.load()) s->stop();
}

}  // namespace duo::serve
