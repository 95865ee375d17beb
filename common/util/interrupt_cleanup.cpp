#include "common/util/interrupt_cleanup.h"

#include <unistd.h>

#include <csignal>

#include <atomic>
#include <cstring>

namespace duo {
namespace {

// A fixed table the handler can walk without allocating or locking: a slot is
// claimed by flipping `used`, its path written, then `ready` set.
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
struct Slot {
  std::atomic<bool> used{false}, ready{false};
  char path[kPathBytes];
};
Slot g_slots[kSlots];
// Children to pass the signal on to: 0 is a free slot.
std::atomic<pid_t> g_children[kSlots];
static_assert(std::atomic<pid_t>::is_always_lock_free, "read from a signal handler");

// A signal while a DeferredInterrupts lives: recorded first, then the count
// read, so either the handler or the guard's end (which reads it after its
// decrement) acts on it, possibly both: a second pass only repeats the first.
std::atomic<int> g_deferring{0}, g_deferred_signal{0};

void remove_pending_and_reraise(int signal) {
  for (const std::atomic<pid_t>& child : g_children)
    if (const pid_t pid = child.load(std::memory_order_acquire); pid > 0) ::kill(pid, signal);  // async-signal-safe
  for (Slot& s : g_slots)
    if (s.ready.load(std::memory_order_acquire)) ::unlink(s.path);  // async-signal-safe
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

}  // namespace

void install_interrupt_cleanup() {
  struct sigaction action {};
  action.sa_handler = [](int signal) {
    g_deferred_signal.store(signal);
    if (g_deferring.load() == 0) remove_pending_and_reraise(signal);
  };
  sigemptyset(&action.sa_mask);
  // A signal the parent set to be ignored stays ignored (nohup, a shell's `&`
  // without job control): POSIX keeps SIG_IGN across exec for this purpose.
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction inherited {};
    if (::sigaction(s, nullptr, &inherited) == 0 && inherited.sa_handler == SIG_IGN) continue;
    ::sigaction(s, &action, nullptr);
  }
}

PendingOutput::PendingOutput(const std::filesystem::path& temporary) {
  const std::string text = temporary.string();
  if (text.size() >= kPathBytes) return;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_slots[i].used.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].ready.store(true, std::memory_order_release);
    slot_ = i;
    return;
  }
}

PendingOutput::~PendingOutput() {
  if (slot_ < 0) return;
  g_slots[slot_].ready.store(false, std::memory_order_release);
  g_slots[slot_].used.store(false, std::memory_order_release);
}

DeferredInterrupts::DeferredInterrupts() { g_deferring.fetch_add(1); }

DeferredInterrupts::~DeferredInterrupts() {
  g_deferring.fetch_sub(1);
  if (const int signal = g_deferred_signal.exchange(0); signal != 0) remove_pending_and_reraise(signal);
}

ForwardedInterrupt::ForwardedInterrupt(pid_t child) {
  for (int i = 0; i < kSlots; ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, child, std::memory_order_acq_rel)) {
      slot_ = i;
      return;
    }
  }
}

ForwardedInterrupt::~ForwardedInterrupt() {
  if (slot_ >= 0) g_children[slot_].store(0, std::memory_order_release);
}

}  // namespace duo
