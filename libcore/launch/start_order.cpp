#include "launch/start_order.hpp"

#include <map>

namespace helix::launch {

namespace {

// A cycle among the processes not yet ordered, written "a -> b -> a": follow unresolved
// dependencies from any remaining process until one repeats.
std::string cycle_text(const std::vector<ProcessSpec>& processes,
                       const std::map<std::string, std::size_t>& index,
                       const std::vector<bool>& placed) {
  std::size_t at = 0;
  while (placed[at]) ++at;
  std::vector<std::size_t> path;
  std::vector<int> seen(processes.size(), -1);
  while (seen[at] < 0) {
    seen[at] = static_cast<int>(path.size());
    path.push_back(at);
    for (const std::string& d : processes[at].depends_on) {
      const std::size_t next = index.at(d);
      if (!placed[next]) {
        at = next;
        break;
      }
    }
  }
  std::string text;
  for (std::size_t k = static_cast<std::size_t>(seen[at]); k < path.size(); ++k) {
    text += processes[path[k]].name + " -> ";
  }
  return text + processes[at].name;
}

}  // namespace

StartOrder start_order(const std::vector<ProcessSpec>& processes) {
  StartOrder result;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < processes.size(); ++i) index.emplace(processes[i].name, i);
  for (const ProcessSpec& p : processes) {
    for (const std::string& d : p.depends_on) {
      if (index.count(d) == 0) {
        result.reason = "process '" + p.name + "' depends on unknown process '" + d + "'";
        return result;
      }
    }
  }
  std::vector<bool> placed(processes.size(), false);
  while (result.order.size() < processes.size()) {
    bool progressed = false;
    for (std::size_t i = 0; i < processes.size(); ++i) {
      if (placed[i]) continue;
      bool free = true;
      for (const std::string& d : processes[i].depends_on) free = free && placed[index.at(d)];
      if (free) {
        placed[i] = true;
        result.order.push_back(i);
        progressed = true;
        break;  // restart from the top: ties in file order
      }
    }
    if (!progressed) {
      result.reason = "dependency cycle " + cycle_text(processes, index, placed);
      result.order.clear();
      return result;
    }
  }
  return result;
}

}  // namespace helix::launch
