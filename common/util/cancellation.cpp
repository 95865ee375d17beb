#include "common/util/cancellation.h"

#include <atomic>

namespace duo {
namespace {
std::atomic<bool> cancelled{false};
}  // namespace

void request_cancel() { cancelled.store(true, std::memory_order_relaxed); }
void clear_cancel() { cancelled.store(false, std::memory_order_relaxed); }
bool cancel_requested() { return cancelled.load(std::memory_order_relaxed); }
void throw_if_cancelled() {
  if (cancel_requested()) throw Cancelled();
}

}  // namespace duo
