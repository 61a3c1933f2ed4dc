#include "stop_signal.h"

#include <pthread.h>
#include <signal.h>

#include <ctime>

namespace coulomb {
namespace {

sigset_t stop_signals() {
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGINT);
  return stop;
}

}  // namespace

void block_stop_signals() {
  const sigset_t stop = stop_signals();
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
}

int wait_for_stop_signal(double timeout) {
  if (!(timeout > 0.0)) timeout = 0.0;
  const sigset_t stop = stop_signals();
  timespec t{};
  t.tv_sec = static_cast<time_t>(timeout);
  t.tv_nsec = static_cast<long>((timeout - static_cast<double>(t.tv_sec)) * 1e9);
  const int s = sigtimedwait(&stop, nullptr, &t);
  return s > 0 ? s : 0;
}

void unblock_stop_signals() {
  const sigset_t stop = stop_signals();
  pthread_sigmask(SIG_UNBLOCK, &stop, nullptr);
}

}  // namespace coulomb
