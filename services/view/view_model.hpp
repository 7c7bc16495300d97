// helix-view's model of the flight it shows (docs/view.md): the vehicle's last plan, its flown
// path and pose, the controller's tracking status and every service's health, taken from the
// contract's samples and given to the page as JSON events. A page that connects gets snapshot();
// then updates() every period. Memory is bounded: the flown path and the plotted series keep at
// most kMaxPoints points, one per kPointSpacing (less 1 us) of the vehicle's time, thinned to every
// other point (at twice the spacing) when full, so an hour-long flight costs what a short one does.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "control.h"
#include "health.h"
#include "planning.h"
#include "vehicle.h"

namespace helix::view {

inline constexpr std::size_t kMaxPoints = 20000;  // per series
inline constexpr double kPointSpacing = 0.1;      // s of the vehicle's time between points

// One server-sent event: its name (plan, state, tracking, health, reset) and its JSON data.
struct ViewEvent {
  std::string name;
  std::string data;
};

// Points one per `spacing` s, thinned by half when kMaxPoints are held.
template <class Point>
struct ThinnedSeries {
  std::vector<Point> points;
  double spacing = kPointSpacing;
  double last_t = 0.0;
  std::size_t unsent = 0;  // points not yet given in an update
  bool thinned = false;    // thinned since the last update: the page must take it whole
  // Adds p (at time t) if t is `spacing` past the last point; returns whether it did.
  bool add(double t, const Point& p);
};

class ViewModel {
 public:
  // vehicle_id: the vehicle shown; empty = the first one a plan or a state names.
  explicit ViewModel(std::string vehicle_id);

  void take(const helix::PlannedTrajectory& plan);
  void take(const helix::VehicleState& state);
  void take(const helix::TrackingStatus& status);
  void take(const helix::Health& health);

  // What changed since the last call: a new plan whole, the pose and the path points added, the
  // tracking status with its series points added, the heartbeats received.
  std::vector<ViewEvent> updates();
  // Everything a page that connects now needs to draw what an old one shows.
  std::vector<ViewEvent> snapshot() const;

  const std::string& vehicle_id() const { return vehicle_id_; }
  std::size_t flown_points() const { return flown_.points.size(); }
  std::size_t series_points() const { return series_.points.size(); }

 private:
  struct TrackingPoint {
    double t;                            // s, the status's stamp
    double n;                            // load factor flown (estimated)
    double n_goal;                       // planned at the goal point
    double position_error;               // m, |r - r*|
    std::array<double, 3> r_body_error;  // m, drift along b1, b2, b3 (67)
    double chi_error;                    // rad (68)
  };
  bool ours(const std::string& vehicle_id);
  std::string state_json(bool whole) const;
  std::string tracking_json(bool whole) const;

  std::string vehicle_id_;
  std::string plan_json_;                     // the last plan, as sent
  std::vector<std::string> primitive_names_;  // per primitive of that plan
  bool plan_unsent_ = false;
  bool has_state_ = false, has_status_ = false;
  helix::VehicleState state_;
  helix::TrackingStatus status_;
  ThinnedSeries<std::array<double, 3>> flown_;
  ThinnedSeries<TrackingPoint> series_;
  bool state_unsent_ = false, status_unsent_ = false;
  std::map<std::string, std::string> health_;  // service -> its last heartbeat, as sent
  std::vector<std::string> health_unsent_;
};

}  // namespace helix::view
