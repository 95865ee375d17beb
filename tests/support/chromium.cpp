#include "tests/support/chromium.h"

#include <cstdlib>
#include <sstream>

#include <gtest/gtest.h>

#include "common/util/subprocess.h"
#include "common/util/text_file.h"

namespace duo::test {

namespace fs = std::filesystem;

fs::path find_chromium() {
  if (fs::exists("/usr/bin/chromium")) return "/usr/bin/chromium";
  return find_program("chromium");
}

namespace {

// Headless, with a fresh profile beside `beside`, no network and no
// background services (the page must stand on its own), for `seconds`.
std::string headless(const fs::path& chromium, const fs::path& beside, int seconds) {
  const fs::path profile = beside.parent_path() / ("profile_" + beside.stem().string());
  fs::create_directories(profile);
  return "timeout " + std::to_string(seconds) + " '" + chromium.string() +
         "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync"
         " --user-data-dir='" + profile.string() + "'";
}

}  // namespace

std::string load_in_chromium(const fs::path& chromium, const fs::path& page, const fs::path& screenshot) {
  const fs::path log = screenshot.parent_path() / (screenshot.stem().string() + ".log");
  const std::string command = headless(chromium, screenshot, 15) + " --enable-logging=stderr --v=0 --screenshot='" +
                              screenshot.string() + "' --window-size=1200,900 'file://" + page.string() +
                              "' >/dev/null 2>'" + log.string() + "'";
  const int rc = std::system(command.c_str());
  EXPECT_EQ(rc, 0) << command << "\n" << read_text(log);
  return read_text(log);
}

std::string dump_dom_in_chromium(const fs::path& chromium, const fs::path& page) {
  const fs::path dom = page.parent_path() / (page.stem().string() + ".dom");
  const std::string command = headless(chromium, page, 30) + " --virtual-time-budget=10000 --dump-dom 'file://" +
                              page.string() + "' >'" + dom.string() + "' 2>/dev/null";
  const int rc = std::system(command.c_str());
  EXPECT_EQ(rc, 0) << command;
  return read_text(dom);
}

std::string console_lines(const std::string& log) {
  std::string lines, line;
  std::stringstream in(log);
  while (std::getline(in, line))
    if (line.find(":CONSOLE") != std::string::npos) lines += line + "\n";
  return lines;
}

}  // namespace duo::test
