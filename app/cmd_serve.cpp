// duorender serve [SCENE_OR_DIR] [--port N] [--bind ADDR --allow-remote]:
// the interactive explorer in the browser (serve/server.h, serve/explorer.h).
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include <pthread.h>

#include "app/commands.h"
#include "serve/server.h"

namespace duo::app {
namespace {

struct ServeArgs {
  std::string folder = DUO_SCENES_DIR;
  serve::ServeOptions options;
};

int run_serve(const ServeArgs& a) {
  serve::Explorer explorer(a.folder);
  // SIGINT and SIGTERM are taken by one thread that stops the server, so
  // every request in flight ends before the process does; blocked here, before
  // any other thread exists, so that no other thread takes them. SIGUSR1
  // ends that thread when the server never ran.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::thread stopper([&] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    serve::stop_serving();
  });
  try {
    serve::serve(explorer, a.options, [&](int port) {
      std::printf("duorender serve: http://%s:%d/ serving %s (Ctrl-C to stop)\n", a.options.bind.c_str(), port,
                  explorer.folder().c_str());
      std::fflush(stdout);
    });
  } catch (...) {
    pthread_kill(stopper.native_handle(), SIGUSR1);  // the server never ran: end the stopper too
    stopper.join();
    throw;
  }
  stopper.join();
  std::printf("duorender serve: stopped\n");
  return 0;
}

}  // namespace

Subcommand add_serve_command(CLI::App& app) {
  auto a = std::make_shared<ServeArgs>();
  CLI::App* cmd = app.add_subcommand("serve", "An interactive explorer in the browser: move the light, watch the acne, "
                                              "read the numbers");
  cmd->add_option("scene", a->folder, "A scene file or a folder of them (default: the bundled scenes)");
  cmd->add_option("--port", a->options.port, "TCP port (0: any free one)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd->add_option("--bind", a->options.bind, "Address to listen on (default 127.0.0.1; another needs --allow-remote)")
      ->capture_default_str();
  cmd->add_flag("--allow-remote", a->options.allow_remote,
                "Allow a non-loopback --bind: the explorer has no authentication");
  return {cmd, [a] { return run_serve(*a); }};
}

}  // namespace duo::app
