// The events helix-view sends to every connected page, from one producer (the service's loop,
// which alone touches the ViewModel) to the web server's threads, one per page. A page joins
// with a snapshot made by the producer at its next publish, so the snapshot and the events that
// follow it never overlap or leave a gap; a page more than `capacity` events behind is told so
// and joins again.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <vector>

#include "view_model.hpp"

namespace helix::view {

class EventStream {
 public:
  explicit EventStream(std::size_t capacity = 4096) : capacity_(capacity) {}

  using Events = std::function<std::vector<ViewEvent>()>;
  // The producer, once per period: takes `updates()` into the stream; makes `snapshot()` too when
  // a page waits to join.
  void publish(const Events& updates, const Events& snapshot);

  // A page joining: waits (up to `timeout`) for the next publish; false if none came or the
  // stream stopped. `next` is the sequence number of the first event after the snapshot.
  bool join(std::vector<ViewEvent>& snapshot, std::uint64_t& next,
            std::chrono::milliseconds timeout);

  enum class Read { kEvents, kTimeout, kBehind, kStopped };
  // The events from sequence number `next` on, waiting up to `timeout` for one; `next` advances.
  Read read(std::uint64_t& next, std::vector<ViewEvent>& events, std::chrono::milliseconds timeout);

  // Wakes every waiting page: each read or join returns kStopped / false from now on.
  void stop();

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<ViewEvent> events_;  // sequence numbers first_ .. first_ + size - 1
  std::uint64_t first_ = 0;
  int waiting_to_join_ = 0;
  std::uint64_t snapshots_made_ = 0;
  std::vector<ViewEvent> snapshot_;
  std::uint64_t snapshot_next_ = 0;
  bool stopped_ = false;
};

}  // namespace helix::view
