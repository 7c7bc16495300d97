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

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "library/motion_library.hpp"
#include "smoother/climb_primitive.hpp"
#include "smoother/library_index.hpp"
#include "smoother/plan.hpp"
#include "smoother/selection.hpp"
#include "smoother/spiral_primitive.hpp"
#include "smoother/turn_primitive.hpp"

namespace helix::smoother {

// m, the |Δz| (45) below which a segment is flown level: no primitive 2 or 3 is planned for it.
inline constexpr double kAltitudeTolerance = 1e-9;
// m, slack of the room checks (44), (51) and of the baselines' segment room.
inline constexpr double kRoomTolerance = 1e-9;

// True when a segment's altitude change Δz (down) is flown, by primitive 2 or 3 (or the
// baselines' climb trim).
inline bool changes_altitude(double delta_z) { return std::abs(delta_z) >= kAltitudeTolerance; }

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

  // The room of the transition at a way-point (44), (51): on the segment before and after it.
  struct Room {
    double before = 0.0;
    double after = 0.0;
    bool fits(double xi, double eta) const {
      return !(xi > before + kRoomTolerance) && !(eta > after + kRoomTolerance);
    }
  };
  // A way-point's decision in pass 2.
  struct Choice {
    int index = -1;  // into turns (or spirals when spiral); 0 when straight; -1: none fits
    int climb = -1;  // primitive-2 candidate of the segment before, -1: none
    bool spiral = false;
  };

  bool fail(PlanError error, int where, const char* format, ...)
      __attribute__((format(printf, 4, 5)));
  bool fail_altitude(int segment);
  // Validation: the library-independent checks (mission_check.hpp), then the work arrays.
  bool validate(const Mission& mission, const PlanOptions& options);
  bool prepare_segments(const Mission& mission);
  bool prepare_end_speeds(const Mission& mission);
  bool prepare_speed_changes();
  bool find_speed_change(int segment, int from, int to, const library::Maneuver** out);
  void prepare_corners();
  // Pass 1.
  bool evaluate_candidates();
  void evaluate_climbs(std::size_t r);
  void evaluate_turns(std::size_t r);
  void evaluate_spirals(std::size_t r);
  // Pass 2.
  bool select_compatibilized(Strategy strategy);
  bool select_last_segment();
  bool select_corner(std::size_t r, double eta_prev, Strategy strategy, bool least_eta);
  bool corner_room(std::size_t r, double eta_prev, Room* room);
  Choice choose_straight(std::size_t r, const Room& room);
  Choice choose_turn(std::size_t r, const Room& room, const Ranking& ranking);
  Choice choose_spiral(std::size_t r, const Room& room, const Ranking& ranking);
  bool fail_corner(std::size_t r, const Room& room);
  void record_corner(std::size_t r, const Choice& choice, const Ranking& ranking);
  int best_climb(int segment, double room) const;
  // Pass 3 and the baselines.
  bool build_compatibilized(const Mission& mission);
  bool build_segment(std::size_t r);
  bool build_corner(int w);
  bool select_and_build_instant(const Mission& mission);
  bool build_instant_segment(std::size_t r, double* eta_prev);
  bool instant_climb(std::size_t r, SegmentDecision& out, int* climb);
  bool instant_turn(std::size_t r, int* turn, double* xi_next, double* turn_time);
  bool record_instant_turn(std::size_t r, int turn, double xi_next, double turn_time);
  bool check_cosine_support(double support);
  bool verify_end(const Mission& mission);

  // The chain: its start (pose at W_0, hover), its end (final speed change, hover) with their
  // decisions, the segment decisions and the coasting of a segment up to `target` (m along it).
  bool begin_chain(const Mission& mission);
  bool end_chain(const Mission& mission, const library::Maneuver* final_change);
  SegmentDecision& begin_segment(std::size_t r);
  bool coast_to(std::size_t r, double target, SegmentDecision& out);
  PlannedPrimitive* next_primitive(Role role, double duration, int waypoint);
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
