// `helix topics`: the topic contract as a table or JSON, from the DDS layer's catalog.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.h"
#include "helix_dds/topic_catalog.hpp"

namespace helix::cli {

namespace {
// "a b c" -> ["a", "b", "c"]: the catalog's identities, one JSON string each.
nlohmann::json identities(std::string_view list) { return helix::dds::identities_of(list); }

// "a b c" -> "a, b, c" for the table.
std::string joined(std::string_view list) {
  std::string out;
  for (const auto& name : helix::dds::identities_of(list)) {
    out += (out.empty() ? "" : ", ") + name;
  }
  return out;
}

void run_topics(bool json) {
  const auto catalog = helix::dds::topic_catalog();
  if (json) {
    nlohmann::json out = {{"schema_version", helix::SCHEMA_VERSION},
                          {"topics", nlohmann::json::array()}};
    for (const auto& t : catalog) {
      out["topics"].push_back({{"name", t.name},
                               {"type", t.type},
                               {"qos_class", helix::dds::profile_base(t.topic_class)},
                               {"key", t.key},
                               {"writers", identities(t.writers)},
                               {"readers", identities(t.readers)}});
    }
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::cout << "schema version " << helix::SCHEMA_VERSION << '\n';
  std::cout << std::left << std::setw(30) << "topic" << std::setw(28) << "type" << std::setw(15)
            << "qos"
            << "writers -> readers\n";
  for (const auto& t : catalog) {
    std::cout << std::setw(30) << t.name << std::setw(28) << t.type << std::setw(15)
              << helix::dds::profile_base(t.topic_class) << joined(t.writers) << " -> "
              << joined(t.readers) << '\n';
  }
}
}  // namespace

void add_topics_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("topics", "List the topics of the contract with type and QoS");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "JSON output");
  cmd->callback([json] { run_topics(*json); });
}

}  // namespace helix::cli
