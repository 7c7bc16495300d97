#include "helix_dds/health_reporter.hpp"

#include <unistd.h>

#include <array>

#include "common.h"
#include "helix_dds/topic_catalog.hpp"
#include "helix_dds/wall_clock.hpp"

namespace helix::dds {

namespace {

std::string host_name() {
  std::array<char, 256> buffer{};
  if (gethostname(buffer.data(), buffer.size() - 1) != 0) {
    return "unknown";
  }
  return std::string(buffer.data()).substr(0, 64);
}
}  // namespace

HealthReporter::HealthReporter(Participant& participant, const std::string& service,
                               const std::string& vehicle_id, std::chrono::milliseconds period)
    : writer_(participant, std::string(helix::TOPIC_HEALTH), TopicClass::kHealth),
      period_(period),
      started_(std::chrono::steady_clock::now()) {
  if (service.empty() || service.size() > 64) {
    throw DdsError("health service name must have 1 to 64 characters, got '" + service + "'");
  }
  health_.schema_version(helix::SCHEMA_VERSION);
  health_.service(service);
  health_.host(host_name());
  health_.pid(static_cast<uint32_t>(getpid()));
  health_.vehicle_id(vehicle_id.substr(0, 64));
  health_.software_version(HELIX_VERSION);
  health_.state(helix::HEALTH_STATE_STARTING);
  health_.period(std::chrono::duration<double>(period).count());
  thread_ = std::thread([this] { run(); });
}

HealthReporter::~HealthReporter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    health_.state(helix::HEALTH_STATE_STOPPING);
    beat_locked();
  }
  wake_.notify_all();
  thread_.join();
  // The STOPPING beat must reach the monitors before the writer goes, or a service that stopped
  // in order is reported LOST (seen under CI load): wait for its acknowledgements, bounded.
  static_cast<void>(writer_.wait_for_acknowledgments(std::chrono::milliseconds(500)));
}

void HealthReporter::set_state(helix::HealthState state, std::string last_error) {
  std::lock_guard lock(mutex_);
  health_.state(state);
  health_.last_error(std::move(last_error));
  beat_locked();
}

bool HealthReporter::update(helix::HealthState state, const std::string& last_error,
                            std::chrono::milliseconds reason_interval) {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const bool changed = state != health_.state();
  if (!changed && (last_error == health_.last_error() || now - reason_sent_ < reason_interval)) {
    return false;
  }
  health_.state(state);
  health_.last_error(last_error);
  reason_sent_ = now;
  beat_locked();
  return changed;
}

void HealthReporter::beat_locked() {
  health_.wall_stamp(helix::dds::wall_clock_now());
  health_.uptime(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
  try {
    writer_.write(health_);
  } catch (const DdsError&) {
    // A heartbeat that cannot be sent is noticed by the monitors as a missed deadline.
  }
  health_.sequence_number(health_.sequence_number() + 1);
}

void HealthReporter::run() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    beat_locked();
    wake_.wait_for(lock, period_, [this] { return stop_; });
  }
}

}  // namespace helix::dds
