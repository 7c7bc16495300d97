// The path smoother of section III: compatibilizes a way-point path with the motion library in
// closed form (primitives 1-3, speed changes, hover ends), or plans the section IV-C baselines,
// and samples the goal trajectory; hard real time: every buffer is allocated at construction.
//
// Operation count of plan(), per way-point, with N_t the most level turns, N_c the most straight
// climbs/descents and N_s the most climbing/descending turns the library has at one speed:
//   pass 1 (candidates):  2 N_t evaluations of (36)-(42) (~150 flops each, both turn senses),
//                         N_s N_t of (54)-(62) (~250 flops), N_c of (49)-(52) (~60 flops);
//   pass 2 (selection):   at most 2 (2 N_t N_c + N_s N_t) comparisons with the room checks (44),
//                         (51): a way-point is decided at most twice (one retry of the one before);
//   pass 3 (sequence):    at most 9 primitives chained by (20c) and (27) (~100 flops each);
// plus O(L) per segment for the speed look-up (L = straight-and-level trims) and, when sampling,
// O(1) per goal sample (a cursor walks the primitives and the maneuver histories). No loop depends
// on anything but these counts; nothing allocates after construction.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "library/motion_library.hpp"
#include "smoother/climb_primitive.hpp"
#include "smoother/library_index.hpp"
#include "smoother/plan.hpp"
#include "smoother/spiral_primitive.hpp"
#include "smoother/turn_primitive.hpp"

namespace helix::smoother {

struct Capacities {
  std::size_t max_waypoints = 64;
  std::size_t max_primitives = 1024;
  std::size_t max_samples = 200000;
};

class Smoother {
 public:
  // Indexes `library` (which must outlive the smoother) and preallocates every buffer.
  Smoother(const library::MotionLibrary& library, const Capacities& capacities = {});

  // Plans `mission`; the result stays valid until the next call. No allocation, no exception.
  const PlanStatus& plan(const Mission& mission, const PlanOptions& options = {});

  const PlanStatus& status() const { return status_; }
  std::span<const PlannedPrimitive> primitives() const {
    return {primitives_.data(), n_primitives_};
  }
  std::span<const WaypointDecision> decisions() const { return {decisions_.data(), n_waypoints_}; }
  std::span<const SegmentDecision> segments() const {
    return {segments_.data(), n_waypoints_ > 0 ? n_waypoints_ - 1 : 0};
  }
  std::span<const GoalSample> samples() const { return {samples_.data(), n_samples_}; }
  double total_time() const { return total_time_; }
  // The largest load factor of the goal samples; NaN when the plan was not sampled.
  double max_load_factor() const { return max_load_factor_; }
  const LibraryIndex& index() const { return index_; }
  const Capacities& capacities() const { return capacities_; }

 private:
  struct SegmentWork {
    Vec3d start = Vec3d::Zero();     // W_r
    Vec3d tangent = Vec3d::UnitX();  // horizontal unit t_r
    double length = 0.0;             // horizontal
    double delta_z = 0.0;            // down
    int level = -1;                  // straight-and-level trim index of the segment's speed
    const library::Maneuver* speed_change = nullptr;  // at the start (from the speed before)
    const library::Maneuver* final_change = nullptr;  // last segment: to the final speed
    double speed_change_length = 0.0;
    int n_climbs = 0;
    int climb = -1;  // chosen primitive-2 candidate, -1: none
    bool via_spiral = false;
  };
  struct CornerWork {
    Corner corner;
    double delta_chi = 0.0;
    int n_turns = 0;  // normal sense first, then opposite
    int n_normal = 0;
    int n_spirals = 0;
    double xi_lower_bound = 0.0;
    int choice = -1;  // index into turns (or spirals when spiral)
    bool spiral = false;
    bool straight = false;
    double xi = 0.0;
    double eta = 0.0;
    bool least_eta = false;  // decided for the room of the next way-point
  };

  bool fail(PlanError error, int where, const char* format, ...);
  bool validate(const Mission& mission, const PlanOptions& options);
  bool evaluate_candidates();
  bool select_compatibilized(Strategy strategy);
  bool select_corner(std::size_t r, double eta_prev, Strategy strategy, bool least_eta);
  bool build_compatibilized(const Mission& mission);
  bool select_and_build_instant(const Mission& mission);
  bool check_cosine_support(double support);
  bool verify_end(const Mission& mission);
  int best_climb(int segment, double room) const;

  bool push_trim(const library::Trim& trim, double duration, Role role, int waypoint);
  bool push_maneuver(const library::Maneuver& maneuver, Role role, int waypoint);

  TurnCandidate* turns(int r) { return &turn_buffer_[r * turn_stride_]; }
  const TurnCandidate* turns(int r) const { return &turn_buffer_[r * turn_stride_]; }
  SpiralCandidate* spirals(int r) { return &spiral_buffer_[r * spiral_stride_]; }
  const SpiralCandidate* spirals(int r) const { return &spiral_buffer_[r * spiral_stride_]; }
  ClimbCandidate* climbs(int r) { return &climb_buffer_[r * climb_stride_]; }
  const ClimbCandidate* climbs(int r) const { return &climb_buffer_[r * climb_stride_]; }

  LibraryIndex index_;
  Capacities capacities_;
  std::size_t turn_stride_;
  std::size_t spiral_stride_;
  std::size_t climb_stride_;
  std::vector<TurnCandidate> turn_buffer_;
  std::vector<SpiralCandidate> spiral_buffer_;
  std::vector<ClimbCandidate> climb_buffer_;
  std::vector<SegmentWork> work_segments_;
  std::vector<CornerWork> work_corners_;
  std::vector<SegmentDecision> segments_;
  std::vector<WaypointDecision> decisions_;
  std::vector<PlannedPrimitive> primitives_;
  std::vector<GoalSample> samples_;

  PlanStatus status_;
  std::size_t n_waypoints_ = 0;
  std::size_t n_primitives_ = 0;
  std::size_t n_samples_ = 0;
  double total_time_ = 0.0;
  double max_load_factor_ = 0.0;
  // Pose of the chain while building: position, track, time.
  Vec3d pose_r_ = Vec3d::Zero();
  double pose_chi_ = 0.0;
  double pose_t_ = 0.0;
  int initial_level_ = -1;
  int final_level_ = -1;
  int hover_ = -1;
  Strategy strategy_ = Strategy::kMinimumTime;
};

}  // namespace helix::smoother
