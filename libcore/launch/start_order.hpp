// The order in which a system's processes start: every process after the processes it depends
// on, ties kept in file order (Kahn's algorithm on the depends_on graph).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "launch/system_file.hpp"

namespace helix::launch {

struct StartOrder {
  std::vector<std::size_t> order;  // indices into SystemFile::processes
  std::string reason;  // an unknown dependency, or the cycle "a -> b -> a"; empty when ok
  bool ok() const { return reason.empty(); }
};

StartOrder start_order(const std::vector<ProcessSpec>& processes);

}  // namespace helix::launch
