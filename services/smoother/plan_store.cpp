#include "plan_store.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "config/atomic_file.hpp"
#include "helix_dds/cdr.hpp"
#include "planningPubSubTypes.h"

namespace helix::smoother_service {

namespace fs = std::filesystem;

PlanStore::PlanStore(std::string folder) : folder_(std::move(folder)) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec || !fs::is_directory(folder_)) {
    throw config::FileError(folder_ + ": cannot create the plan store folder" +
                            (ec ? ": " + ec.message() : ""));
  }
}

std::string PlanStore::path_of(const std::string& vehicle_id) const {
  std::string name;
  for (const unsigned char c : vehicle_id) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-';
    if (plain && !(name.empty() && c == '.')) {
      name += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      name += hex;
    }
  }
  return (fs::path(folder_) / (name + ".plan")).string();
}

void PlanStore::save(const helix::PlannedTrajectory& plan) const {
  std::vector<std::uint8_t> bytes;
  const std::string path = path_of(plan.vehicle_id().to_string());
  if (!dds::encode<helix::PlannedTrajectoryPubSubType>(plan, bytes)) {
    throw config::FileError(path + ": the plan could not be encoded");
  }
  config::write_file_atomically(path, bytes);
}

std::vector<helix::PlannedTrajectory> PlanStore::load(std::vector<std::string>& problems) const {
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder_, ec)) {
    if (entry.path().extension() == ".plan") paths.push_back(entry.path().string());
  }
  if (ec) problems.push_back(folder_ + ": cannot list: " + ec.message());
  std::sort(paths.begin(), paths.end());
  std::vector<helix::PlannedTrajectory> plans;
  for (const std::string& path : paths) {
    try {
      const auto bytes = config::read_binary_file(path, kMaxPlanFileBytes);
      helix::PlannedTrajectory plan;
      if (!dds::decode<helix::PlannedTrajectoryPubSubType>(bytes, plan)) {
        problems.push_back(path + ": not a planned trajectory (cut short or corrupt)");
      } else if (plan.schema_version() != helix::SCHEMA_VERSION) {
        problems.push_back(path + ": schema version " + std::to_string(plan.schema_version()) +
                           ", this smoother speaks " + std::to_string(helix::SCHEMA_VERSION));
      } else if (path_of(plan.vehicle_id().to_string()) != path) {
        problems.push_back(path + ": holds the plan of vehicle '" + plan.vehicle_id().to_string() +
                           "', not of its file name");
      } else {
        plans.push_back(std::move(plan));
      }
    } catch (const config::FileError& e) {
      problems.push_back(e.what());
    }
  }
  return plans;
}

}  // namespace helix::smoother_service
