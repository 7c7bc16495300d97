#include "event_stream.hpp"

namespace helix::view {

void EventStream::publish(const Events& updates, const Events& snapshot) {
  std::vector<ViewEvent> fresh = updates();
  std::lock_guard<std::mutex> lock(mutex_);
  for (ViewEvent& e : fresh) events_.push_back(std::move(e));
  while (events_.size() > capacity_) {
    events_.pop_front();
    ++first_;
  }
  if (waiting_to_join_ > 0) {
    snapshot_ = snapshot();
    snapshot_next_ = first_ + events_.size();
    ++snapshots_made_;
  }
  changed_.notify_all();
}

bool EventStream::join(std::vector<ViewEvent>& snapshot, std::uint64_t& next,
                       std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t made = snapshots_made_;
  ++waiting_to_join_;
  const bool joined =
      changed_.wait_for(lock, timeout, [&] { return stopped_ || snapshots_made_ != made; });
  --waiting_to_join_;
  if (!joined || stopped_) return false;
  snapshot = snapshot_;
  next = snapshot_next_;
  return true;
}

EventStream::Read EventStream::read(std::uint64_t& next, std::vector<ViewEvent>& events,
                                    std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto end = [&] { return first_ + events_.size(); };
  changed_.wait_for(lock, timeout, [&] { return stopped_ || next < end(); });
  if (stopped_) return Read::kStopped;
  if (next < first_) return Read::kBehind;
  if (next >= end()) return Read::kTimeout;
  events.assign(events_.begin() + static_cast<std::ptrdiff_t>(next - first_), events_.end());
  next = end();
  return Read::kEvents;
}

void EventStream::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
  changed_.notify_all();
}

}  // namespace helix::view
