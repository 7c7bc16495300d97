// The smoother's store of accepted plans, so they outlive it (TRANSIENT_LOCAL history dies with
// its writer): one file per vehicle, <folder>/<vehicle id, escaped>.plan, the plan's CDR bytes
// written atomically; at start the smoother republishes what the store holds.
#pragma once

#include <string>
#include <vector>

#include "planning.h"

namespace helix::smoother_service {

// The largest plan file read back (a plan of the smoother's default capacities is < 5 MB).
inline constexpr std::uintmax_t kMaxPlanFileBytes = 64u << 20;

class PlanStore {
 public:
  // Creates `folder` if needed; config::FileError when it cannot.
  explicit PlanStore(std::string folder);

  // Replaces the vehicle's stored plan; config::FileError naming the file when it cannot.
  void save(const helix::PlannedTrajectory& plan) const;

  // Every stored plan of this schema version, in file-name order; what could not be used (a
  // file cut short, of another schema version, unreadable) is named in `problems` and left on
  // disk untouched.
  std::vector<helix::PlannedTrajectory> load(std::vector<std::string>& problems) const;

  // <folder>/<vehicle id>.plan, every byte outside [A-Za-z0-9._-] as %XX (ids may hold '/').
  std::string path_of(const std::string& vehicle_id) const;

  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
};

}  // namespace helix::smoother_service
