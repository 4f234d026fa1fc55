#pragma once
/// @file Ctrl-C during a solve: the first SIGINT or SIGTERM asks the solve to stop at the end of
/// its current iteration, so that the work done so far is written as results; a second one ends
/// the process at once (results folders are written as a whole, so an earlier one stays intact).

#include <memory>

namespace spacetime {

/// Whether an interruption was asked for (a signal under an InterruptionHandler, or
/// requestInterruption()) since the last clearInterruption(). Safe from any thread.
bool interruptionRequested();
/// Asks the running solve to stop at the end of its iteration (what the first signal does).
void requestInterruption();
/// Forgets an earlier request: the next solve runs to its end.
void clearInterruption();

/// Installs the SIGINT and SIGTERM handlers for its lifetime and restores the previous ones
/// after (Python's own, under the bindings). The first signal calls requestInterruption() and
/// says so on standard error; a second ends the process with that signal's default action (a
/// shell sees exit 130 for SIGINT). Construct it on the main thread.
class InterruptionHandler {
 public:
  InterruptionHandler();
  ~InterruptionHandler();
  InterruptionHandler(const InterruptionHandler&) = delete;
  InterruptionHandler& operator=(const InterruptionHandler&) = delete;

 private:
  struct Saved;
  std::unique_ptr<Saved> saved_;
};

/// For its lifetime, the signal that would end the process at once (under an
/// InterruptionHandler) takes effect only when it ends, on whichever thread it arrives. Makes a
/// few renames one step that a second Ctrl-C cannot split.
class SignalsHeldBack {
 public:
  SignalsHeldBack();
  ~SignalsHeldBack();
  SignalsHeldBack(const SignalsHeldBack&) = delete;
  SignalsHeldBack& operator=(const SignalsHeldBack&) = delete;
};

}  // namespace spacetime
