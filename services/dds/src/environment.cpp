#include "helix_dds/environment.hpp"

#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <charconv>
#include <cstdlib>
#include <filesystem>

#include "helix_dds/errors.hpp"
#include "helix_dds/qos_profiles.hpp"

#ifndef HELIX_DEFAULT_QOS_FILE
#error "HELIX_DEFAULT_QOS_FILE must be defined by the build"
#endif

namespace helix::dds {

int parse_domain_id(const std::string& text, const std::string& origin) {
  int value = -1;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last) {
    throw DdsError("domain id '" + text + "' from " + origin + " is not an integer");
  }
  if (value < kMinDomainId || value > kMaxDomainId) {
    throw DdsError("domain id " + text + " from " + origin + " is out of range " +
                   std::to_string(kMinDomainId) + ".." + std::to_string(kMaxDomainId));
  }
  return value;
}

int resolve_domain_id(std::optional<int> cli) {
  if (cli) {
    return parse_domain_id(std::to_string(*cli), "the command line");
  }
  if (const char* env = std::getenv("HELIX_DOMAIN_ID"); env != nullptr && *env != '\0') {
    return parse_domain_id(env, "HELIX_DOMAIN_ID");
  }
  return 0;
}

std::string resolve_participant_profile(const std::string& cli) {
  if (cli != kParticipantProfile) {
    return cli;
  }
  if (const char* env = std::getenv("HELIX_PARTICIPANT_PROFILE"); env != nullptr && *env != '\0') {
    return env;
  }
  return cli;
}

std::string resolve_qos_file(const std::string& cli) {
  std::string path = cli;
  std::string origin = "the command line";
  if (path.empty()) {
    if (const char* env = std::getenv("HELIX_QOS_FILE"); env != nullptr && *env != '\0') {
      path = env;
      origin = "HELIX_QOS_FILE";
    } else {
      path = HELIX_DEFAULT_QOS_FILE;
      origin = "the built-in default";
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw DdsError("QoS profile file '" + path + "' (from " + origin + ") does not exist");
  }
  return path;
}

void disable_intraprocess_delivery() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

}  // namespace helix::dds
