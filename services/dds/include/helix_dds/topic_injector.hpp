// Writers on topics of the contract that take samples as the CDR bytes a recording holds: each is
// decoded with its generated type (cdr.hpp; so its key, and the instance it is written on, are
// its own) and written with the topic's writer QoS (topic_catalog.hpp). The inverse of
// topic_tap.hpp: what a replay of a recording needs without knowing the types.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "helix_dds/participant.hpp"
#include "helix_dds/topic_catalog.hpp"

namespace helix::dds {

class TopicInjectors {
 public:
  // One writer per topic of `topics` (catalog entries). Throws DdsError.
  TopicInjectors(Participant& participant, std::span<const TopicInfo> topics);
  ~TopicInjectors();
  TopicInjectors(const TopicInjectors&) = delete;
  TopicInjectors& operator=(const TopicInjectors&) = delete;

  // Writes the sample `cdr` on topic `topic` (index into the topics); false, writing nothing,
  // when the bytes are not a sample of the topic's type. Throws DdsError when the middleware
  // refuses the write.
  bool write(std::size_t topic, std::span<const std::uint8_t> cdr);

  // Readers currently matched by each writer, in the order of the topics.
  std::vector<int> matched_readers() const;
  // True when every matched reliable reader of every writer acknowledged what was written.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);

  struct Injector;

 private:
  std::vector<std::unique_ptr<Injector>> injectors_;
};

}  // namespace helix::dds
