#pragma once
// Headless Chromium as a page checker: the HTML reports must load with no
// console message, uncaught error or Content-Security-Policy violation.
#include <filesystem>
#include <string>

namespace duo::test {

// /usr/bin/chromium or the first `chromium` on PATH; empty when there is none.
std::filesystem::path find_chromium();

// Loads `page` headless at 1200 x 900 and screenshots it. Returns chromium's
// stderr log, in which every console message, uncaught error and policy
// violation is a line with ":CONSOLE" in it (chromium logs them all at INFO,
// whatever their level). A non-zero exit is a test failure.
std::string load_in_chromium(const std::filesystem::path& chromium, const std::filesystem::path& page,
                             const std::filesystem::path& screenshot);

// Loads `page` headless, runs its scripts for up to 10 s of virtual time,
// and returns the DOM as it then stands (what the scripts wrote into it).
std::string dump_dom_in_chromium(const std::filesystem::path& chromium, const std::filesystem::path& page);
// The ":CONSOLE" lines of such a log; "" for a clean load.
std::string console_lines(const std::string& log);

}  // namespace duo::test
