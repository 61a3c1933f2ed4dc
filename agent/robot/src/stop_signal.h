#pragma once
// SIGTERM and SIGINT as the robot's programs take them: blocked in every thread, and waited
// for with a timeout, so a stop is taken between cycles and never inside one.
namespace coulomb {

// Blocks SIGTERM and SIGINT in the calling thread: call it first in main, before any thread
// starts, so every thread inherits the mask.
void block_stop_signals();
// Waits up to `timeout` s for SIGTERM or SIGINT (blocked before): the signal, or 0.
int wait_for_stop_signal(double timeout);
// After the stop: a second signal ends the process at once, should the shutdown hang.
void unblock_stop_signals();

}  // namespace coulomb
