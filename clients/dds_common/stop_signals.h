#pragma once
// SIGINT/SIGTERM as a polled condition, with no global flag: the signals are blocked in the
// calling thread (call before starting any other thread, which then inherits the mask) and
// fetched with a zero-timeout sigtimedwait from the main loop.

#include <csignal>
#include <ctime>

namespace intent::clients {

class StopSignals {
 public:
  StopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
  }
  // True once SIGINT or SIGTERM has arrived.
  bool requested() {
    const timespec zero{0, 0};
    if (sigtimedwait(&set_, nullptr, &zero) > 0) stopped_ = true;
    return stopped_;
  }

 private:
  sigset_t set_;
  bool stopped_ = false;
};

}  // namespace intent::clients
