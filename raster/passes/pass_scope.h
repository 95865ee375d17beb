#pragma once
// Runs one named pass: GL errors raised inside it are attributed to it (and
// thrown, naming it, when it ends) and its GPU time is measured.
#include <string>
#include <utility>

#include "common/util/cancellation.h"
#include "raster/gl/debug.h"
#include "raster/gl/timer.h"

namespace duo::raster {

// A cancelled render (common/util/cancellation.h) stops before the pass.
template <class Body>
void run_pass(gl::ErrorLog& errors, gl::PassTimer& timer, std::string name, Body&& body) {
  throw_if_cancelled();
  errors.check();  // an error from before the pass is not the pass's
  errors.set_pass(name);
  timer.begin(std::move(name));
  try {
    std::forward<Body>(body)();
  } catch (...) {
    timer.end();
    throw;
  }
  timer.end();
  errors.check();
}

}  // namespace duo::raster
