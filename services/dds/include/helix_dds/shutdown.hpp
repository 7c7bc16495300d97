// Clean shutdown on SIGINT/SIGTERM: the signals are blocked in every thread
// (call block_shutdown_signals() first thing in main, before any DDS thread
// starts) and received synchronously, so no async-signal handler runs.
#pragma once

#include <chrono>

namespace helix::dds {

void block_shutdown_signals();

// Waits up to `timeout` for SIGINT or SIGTERM; true once one has arrived
// (and on every later call).
bool wait_for_shutdown(std::chrono::milliseconds timeout);

// The signal that asked for the shutdown (SIGINT or SIGTERM), 0 while none has arrived.
int shutdown_signal();

}  // namespace helix::dds
