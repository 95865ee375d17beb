#pragma once
// A render's cancellation, for callers that stop one mid-way without ending
// the process (the Python module's Ctrl-C): one flag for the process. The
// ray tracer's tile loop skips the tiles left once it is set, the
// rasterizer stops before its next pass, and both then throw Cancelled, so
// no half-made image is returned or written.
#include <stdexcept>

namespace duo {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("the render was cancelled") {}
};

void request_cancel();      // from any thread
void clear_cancel();        // before the next render
bool cancel_requested();
void throw_if_cancelled();  // throws Cancelled when requested

}  // namespace duo
