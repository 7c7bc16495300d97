#include "builder/library_edit.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "library/validation.hpp"

namespace helix::builder {

namespace {
using Status = EditOutcome::Status;

EditOutcome outcome(Status status, std::uint32_t id, std::string reason) {
  return EditOutcome{status, id, std::move(reason)};
}

// Appends `item` to `items` (the trims or maneuvers of `lib`) and bumps the revision when the
// library stays sound (library::validate_library); otherwise leaves `lib` as it was.
template <class Item>
EditOutcome append_if_sound(library::MotionLibrary& lib, std::vector<Item>& items, Item item,
                            const char* kind) {
  items.push_back(std::move(item));
  const std::vector<std::string> problems = library::validate_library(lib);
  if (!problems.empty()) {
    items.pop_back();
    return outcome(Status::kFailed, library::kNoId,
                   std::string("the solved ") + kind +
                       " would make the library invalid: " + library::summarize_problems(problems));
  }
  ++lib.revision;
  return outcome(Status::kDone, items.back().id, "");
}
}  // namespace

EditOutcome check_add_maneuver(const library::MotionLibrary& lib, std::uint32_t from_trim,
                               std::uint32_t to_trim) {
  const auto* from = lib.find_trim(from_trim);
  const auto* to = lib.find_trim(to_trim);
  if (from == nullptr) {
    return outcome(Status::kRejected, library::kNoId,
                   "departure trim " + std::to_string(from_trim) + " is not in the library");
  }
  if (to == nullptr) {
    return outcome(Status::kRejected, library::kNoId,
                   "arrival trim " + std::to_string(to_trim) + " is not in the library");
  }
  if (const auto* existing = lib.find_maneuver(from_trim, to_trim)) {
    return outcome(Status::kAlreadyPresent, existing->id,
                   "maneuver " + from->name + "->" + to->name + " is already maneuver " +
                       std::to_string(existing->id));
  }
  return outcome(Status::kDone, library::kNoId, "");
}

EditOutcome check_add_trim(const library::MotionLibrary& lib, const std::string& name,
                           const vehicle::FlightCondition& c) {
  if (!name.empty() && lib.find_trim(name) != nullptr) {
    return outcome(Status::kRejected, lib.find_trim(name)->id,
                   "a trim named '" + name + "' already exists");
  }
  if (name.size() > 64) {
    return outcome(Status::kRejected, library::kNoId, "trim name longer than 64 characters");
  }
  if (const std::string problem = vehicle::condition_problem(c); !problem.empty()) {
    return outcome(Status::kRejected, library::kNoId, "flight condition: " + problem);
  }
  for (const library::Trim& t : lib.trims) {
    if (t.condition == c) {
      return outcome(
          Status::kAlreadyPresent, t.id,
          "trim " + std::to_string(t.id) + " '" + t.name + "' has this flight condition");
    }
  }
  return outcome(Status::kDone, library::kNoId, "");
}

EditOutcome add_trim(library::MotionLibrary& lib, const primitives::TrimSolution& solution,
                     const std::string& name) {
  if (!solution.ok()) {
    return outcome(Status::kFailed, library::kNoId,
                   std::string(primitives::to_string(solution.status)) + ": " + solution.reason);
  }
  if (auto check = check_add_trim(lib, name, solution.trim.condition);
      check.status != Status::kDone) {
    return check;
  }
  library::Trim trim = solution.trim;
  trim.id = lib.next_trim_id();
  trim.name = name.empty() ? "trim_" + std::to_string(trim.id) : name;
  return append_if_sound(lib, lib.trims, std::move(trim), "trim");
}

EditOutcome add_maneuver(library::MotionLibrary& lib,
                         const primitives::ManeuverSolution& solution) {
  const auto& m = solution.maneuver;
  if (auto check = check_add_maneuver(lib, m.from_trim, m.to_trim); check.status != Status::kDone) {
    return check;
  }
  if (!solution.ok()) {
    return outcome(Status::kFailed, library::kNoId, "maneuver not solved: " + solution.reason);
  }
  if (!m.verification.passed) {
    return outcome(Status::kFailed, library::kNoId,
                   "maneuver failed verification: end position off by " +
                       std::to_string(m.verification.position_error) + " m, speed by " +
                       std::to_string(m.verification.speed_error) + " m/s");
  }
  library::Maneuver maneuver = m;
  maneuver.id = lib.next_maneuver_id();
  if (maneuver.name.empty()) {
    maneuver.name = lib.find_trim(m.from_trim)->name + "->" + lib.find_trim(m.to_trim)->name;
  }
  return append_if_sound(lib, lib.maneuvers, std::move(maneuver), "maneuver");
}

EditOutcome remove_trim(library::MotionLibrary& lib, std::uint32_t id) {
  const auto it = std::find_if(lib.trims.begin(), lib.trims.end(),
                               [id](const library::Trim& t) { return t.id == id; });
  if (it == lib.trims.end()) {
    return outcome(Status::kRejected, id, "trim " + std::to_string(id) + " is not in the library");
  }
  lib.trims.erase(it);
  std::erase_if(lib.maneuvers,
                [id](const library::Maneuver& m) { return m.from_trim == id || m.to_trim == id; });
  ++lib.revision;
  return outcome(Status::kDone, id, "");
}

EditOutcome remove_maneuver(library::MotionLibrary& lib, std::uint32_t id) {
  const auto removed =
      std::erase_if(lib.maneuvers, [id](const library::Maneuver& m) { return m.id == id; });
  if (removed == 0) {
    return outcome(Status::kRejected, id,
                   "maneuver " + std::to_string(id) + " is not in the library");
  }
  ++lib.revision;
  return outcome(Status::kDone, id, "");
}

}  // namespace helix::builder
