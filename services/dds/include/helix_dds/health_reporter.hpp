// The heartbeat every service publishes on TOPIC_HEALTH (idl/health.idl): a
// background thread sends one Health sample per period; the service only sets
// its state and last error. The last beat before destruction says STOPPING, and the
// destructor waits (at most 500 ms) until the readers have acknowledged it.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "health.h"
#include "healthPubSubTypes.h"
#include "helix_dds/endpoints.hpp"

namespace helix::dds {

class HealthReporter {
 public:
  HealthReporter(Participant& participant, const std::string& service,
                 const std::string& vehicle_id,
                 std::chrono::milliseconds period = std::chrono::milliseconds(1000));
  ~HealthReporter();
  HealthReporter(const HealthReporter&) = delete;
  HealthReporter& operator=(const HealthReporter&) = delete;

  // Sets the state reported from the next beat on (and sends one beat now).
  void set_state(helix::HealthState state, std::string last_error = {});

  // For a service that evaluates its health continuously: sends at once when the state changes,
  // a changed reason alone at most once per `reason_interval` (reasons that carry a running
  // figure would flood the topic). True when the state changed.
  bool update(helix::HealthState state, const std::string& last_error,
              std::chrono::milliseconds reason_interval = std::chrono::milliseconds(1000));

 private:
  void run();
  void beat_locked();

  Writer<helix::HealthPubSubType> writer_;
  helix::Health health_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point reason_sent_{};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace helix::dds
