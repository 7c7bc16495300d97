// `helix plan --remote`: the mission sent as a PathRequest over DDS to helix-smoother, and its
// PlanReply and accepted PlannedTrajectory awaited (plan_remote_command.cpp).
#pragma once

#include <string>

#include "helix_dds/cli_options.hpp"
#include "smoother/mission_file.hpp"

namespace helix::cli {

struct RemotePlanOptions {
  helix::dds::DdsCliOptions dds;
  std::string vehicle_id = "lynx-1";
  std::string library_id;  // empty: the smoother's library
  double timeout = 20.0;   // s for a smoother to match and answer
  std::string out;         // the reply as JSON (`helix plan --json` keys), when given
  bool json = false;       // the reply as JSON on stdout instead of the summary
};

// Sends `mission` (its options as given) and prints the reply's status, reason and summary.
// Throws CliError when no smoother answers within the timeout or the plan is rejected.
void run_remote_plan(const smoother::MissionFile& mission, const RemotePlanOptions& options);

}  // namespace helix::cli
