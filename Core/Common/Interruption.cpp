#include "Core/Common/Interruption.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>

namespace spacetime {
namespace {

// Lock-free atomics: the only state a signal handler may touch besides write(2) and raise(3).
std::atomic<int> requested{0};
std::atomic<int> heldBack{0};  // SignalsHeldBack's nesting depth
std::atomic<int> deferred{0};  // the signal that arrived while held back
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free flags");

void endWith(int signal) {
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

extern "C" void onInterruption(int signal) {
  if (requested.exchange(1) != 0) {
    if (heldBack.load() > 0)
      deferred.store(signal);
    else
      endWith(signal);
    return;
  }
  const char message[] =
      "\ninterrupted: stopping at the end of this iteration and writing the results (again to quit at once)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof(message) - 1);
  (void)ignored;
}

}  // namespace

bool interruptionRequested() { return requested.load() != 0; }
void requestInterruption() { requested.store(1); }
void clearInterruption() { requested.store(0); }

struct InterruptionHandler::Saved {
  struct sigaction interrupt {}, terminate {};
};

InterruptionHandler::InterruptionHandler() : saved_(std::make_unique<Saved>()) {
  struct sigaction action {};
  action.sa_handler = onInterruption;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes in progress go on; the flag is read between iterations
  ::sigaction(SIGINT, &action, &saved_->interrupt);
  ::sigaction(SIGTERM, &action, &saved_->terminate);
}

InterruptionHandler::~InterruptionHandler() {
  ::sigaction(SIGINT, &saved_->interrupt, nullptr);
  ::sigaction(SIGTERM, &saved_->terminate, nullptr);
}

SignalsHeldBack::SignalsHeldBack() { heldBack.fetch_add(1); }

SignalsHeldBack::~SignalsHeldBack() {
  if (heldBack.fetch_sub(1) == 1 && deferred.load() != 0) endWith(deferred.exchange(0));
}

}  // namespace spacetime
