// helix-view's event stream (event_stream.hpp): a page joins with the snapshot made at the next
// publish and then reads exactly the events published after it, none twice, none missed; a page
// further behind than the capacity is told so; stop() wakes a waiting page.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "event_stream.hpp"

namespace helix::view {
namespace {

using namespace std::chrono_literals;

std::vector<ViewEvent> one(int i) { return {{"state", std::to_string(i)}}; }

TEST(EventStream, AJoiningPageGetsTheSnapshotThenEveryLaterEventOnce) {
  EventStream stream(64);
  int published = 0;
  auto publish = [&] {
    ++published;
    stream.publish([&] { return one(published); },
                   [&] {
                     return std::vector<ViewEvent>{{"snapshot", std::to_string(published)}};
                   });
  };
  publish();
  publish();
  std::vector<ViewEvent> snapshot;
  std::uint64_t next = 0;
  std::atomic<bool> joined = false;
  std::thread page([&] { joined = stream.join(snapshot, next, 2000ms); });
  while (!joined) {  // the page waits for the next publish, which makes its snapshot
    std::this_thread::sleep_for(5ms);
    publish();
  }
  page.join();
  ASSERT_EQ(snapshot.size(), 1u);
  const int at = std::stoi(snapshot[0].data);  // the snapshot includes publish `at`'s update
  for (int i = 0; i < 3; ++i) publish();
  std::vector<ViewEvent> events;
  ASSERT_EQ(stream.read(next, events, 0ms), EventStream::Read::kEvents);
  ASSERT_EQ(events.size(), static_cast<std::size_t>(published - at));
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].data, std::to_string(at + 1 + static_cast<int>(i)));
  }
  EXPECT_EQ(stream.read(next, events, 0ms), EventStream::Read::kTimeout);
}

TEST(EventStream, APageBeyondTheCapacityIsToldItIsBehind) {
  EventStream stream(4);
  std::uint64_t next = 0;
  for (int i = 0; i < 6; ++i) {
    stream.publish([&] { return one(i); }, [] { return std::vector<ViewEvent>{}; });
  }
  std::vector<ViewEvent> events;
  EXPECT_EQ(stream.read(next, events, 0ms), EventStream::Read::kBehind);
  next = 2;
  ASSERT_EQ(stream.read(next, events, 0ms), EventStream::Read::kEvents);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events.front().data, "2");
  EXPECT_EQ(next, 6u);
}

TEST(EventStream, StopWakesAWaitingPage) {
  EventStream stream;
  std::uint64_t next = 0;
  std::vector<ViewEvent> events;
  EventStream::Read read = EventStream::Read::kEvents;
  std::thread page([&] { read = stream.read(next, events, 10000ms); });
  std::this_thread::sleep_for(20ms);
  const auto start = std::chrono::steady_clock::now();
  stream.stop();
  page.join();
  EXPECT_EQ(read, EventStream::Read::kStopped);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5000ms);
  std::vector<ViewEvent> snapshot;
  EXPECT_FALSE(stream.join(snapshot, next, 10000ms));
}

}  // namespace
}  // namespace helix::view
