#include "view_model.hpp"

#include "enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

namespace helix::view {

namespace {

using nlohmann::json;

double seconds(const helix::Time& t) { return static_cast<double>(t.sec()) + 1e-9 * t.nanosec(); }

json vec(const helix::Vec3& v) { return {v.x(), v.y(), v.z()}; }

const char* planning_mode_name(helix::PlanningMode m) {
  switch (m) {
    case helix::PLANNING_MODE_COMPATIBILIZED:
      return "compatibilized";
    case helix::PLANNING_MODE_INSTANT_SWITCH:
      return "instant";
    case helix::PLANNING_MODE_COSINE_INTERPOLATION:
      return "cosine";
  }
  return "unknown";
}

// The points from `from` on (all when whole), each as given by `field`.
template <class Point, class Field>
json column(const std::vector<Point>& points, std::size_t from, const Field& field) {
  json out = json::array();
  for (std::size_t i = from; i < points.size(); ++i) out.push_back(field(points[i]));
  return out;
}

}  // namespace

template <class Point>
bool ThinnedSeries<Point>::add(double t, const Point& p) {
  // 1 us short of the spacing still counts: stamps k * 0.02 s made of whole nanoseconds sum to
  // a hair under the next tenth as often as over it.
  if (!points.empty() && t < last_t + spacing - 1e-6) return false;
  if (points.size() == kMaxPoints) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < points.size(); i += 2) points[kept++] = points[i];
    points.resize(kept);
    spacing *= 2.0;
    thinned = true;
  }
  points.push_back(p);
  last_t = t;
  ++unsent;
  return true;
}

ViewModel::ViewModel(std::string vehicle_id) : vehicle_id_(std::move(vehicle_id)) {
  flown_.points.reserve(kMaxPoints);
  series_.points.reserve(kMaxPoints);
}

bool ViewModel::ours(const std::string& vehicle_id) {
  if (vehicle_id_.empty()) vehicle_id_ = vehicle_id;
  return vehicle_id == vehicle_id_;
}

void ViewModel::take(const helix::PlannedTrajectory& plan) {
  if (!ours(plan.vehicle_id().to_string())) return;
  json waypoints = json::array();
  for (const auto& w : plan.waypoints_ned()) waypoints.push_back(vec(w));
  json primitives = json::array();
  primitive_names_.clear();
  for (const auto& p : plan.primitives()) {
    const bool trim = p.primitive_kind() == helix::PRIMITIVE_KIND_TRIM;
    primitive_names_.push_back(std::string(trim ? "trim " : "maneuver ") +
                               std::to_string(p.primitive_id()));
    primitives.push_back({{"name", primitive_names_.back()},
                          {"start_time", p.start_time()},
                          {"duration", p.duration()},
                          {"note", p.note()}});
  }
  json t = json::array(), r = json::array(), n = json::array();
  for (const auto& s : plan.samples()) {
    t.push_back(s.t());
    r.push_back(vec(s.r_ned()));
    n.push_back(s.load_factor());
  }
  plan_json_ = json{{"vehicle_id", plan.vehicle_id().to_string()},
                    {"request_id", plan.request_id()},
                    {"planning_mode", planning_mode_name(plan.planning_mode())},
                    {"library_id", plan.library_id().to_string()},
                    {"total_duration", plan.total_duration()},
                    {"max_load_factor", plan.max_load_factor()},
                    {"sample_period", plan.sample_period()},
                    {"waypoints_ned", std::move(waypoints)},
                    {"primitives", std::move(primitives)},
                    {"samples",
                     {{"t", std::move(t)}, {"r_ned", std::move(r)}, {"load_factor", std::move(n)}}}}
                   .dump();
  plan_unsent_ = true;
}

void ViewModel::take(const helix::VehicleState& state) {
  if (!ours(state.vehicle_id().to_string())) return;
  state_ = state;
  has_state_ = state_unsent_ = true;
  flown_.add(seconds(state.stamp()), {state.r_ned().x(), state.r_ned().y(), state.r_ned().z()});
}

void ViewModel::take(const helix::TrackingStatus& status) {
  if (!ours(status.vehicle_id().to_string())) return;
  status_ = status;
  has_status_ = status_unsent_ = true;
  const auto& e = status.r_ned_error();
  const auto& b = status.r_body_error();
  const double t = seconds(status.stamp());
  series_.add(t, {t,
                  status.load_factor(),
                  status.load_factor_goal(),
                  std::sqrt(e.x() * e.x() + e.y() * e.y() + e.z() * e.z()),
                  {b.x(), b.y(), b.z()},
                  status.chi_error()});
}

void ViewModel::take(const helix::Health& h) {
  const std::string service = h.service().to_string();
  health_[service] = json{
      {"service", service},
      {"host", h.host().to_string()},
      {"pid", h.pid()},
      {"vehicle_id", h.vehicle_id().to_string()},
      {"state", convert::health_state_name(h.state())},
      {"last_error", h.last_error()},
      {"sequence_number", h.sequence_number()},
      {"wall_stamp", seconds(h.wall_stamp())},
      {"period", h.period()},
      {"uptime",
       h.uptime()}}.dump();
  if (std::find(health_unsent_.begin(), health_unsent_.end(), service) == health_unsent_.end()) {
    health_unsent_.push_back(service);
  }
}

std::string ViewModel::state_json(bool whole) const {
  const auto& v = state_.v_ned();
  const auto& q = state_.attitude_quaternion();
  const auto& a = state_.attitude();
  const bool all = whole || flown_.thinned;
  const std::size_t from = all ? 0 : flown_.points.size() - flown_.unsent;
  return json{{"vehicle_id", state_.vehicle_id().to_string()},
              {"t", seconds(state_.stamp())},
              {"r_ned", vec(state_.r_ned())},
              {"q", {q.w(), q.x(), q.y(), q.z()}},
              {"attitude", {a.phi(), a.theta(), a.psi()}},
              {"speed", std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z())},
              {"load_factor", state_.load_factor()},
              {"flown_reset", all},
              {"flown", column(flown_.points, from, [](const auto& p) { return json(p); })}}
      .dump();
}

std::string ViewModel::tracking_json(bool whole) const {
  const auto& s = status_;
  const std::size_t i = s.primitive_index();
  const bool all = whole || series_.thinned;
  const std::size_t from = all ? 0 : series_.points.size() - series_.unsent;
  const auto& p = series_.points;
  return json{
      {"vehicle_id", s.vehicle_id().to_string()},
      {"t", seconds(s.stamp())},
      {"mode", convert::control_mode_name(s.control_mode())},
      {"trajectory_request_id", s.trajectory_request_id()},
      {"trajectory_complete", s.trajectory_complete()},
      {"goal_t", s.goal_t()},
      {"primitive_index", i},
      {"primitive", i < primitive_names_.size() ? primitive_names_[i] : std::string()},
      {"load_factor", s.load_factor()},
      {"load_factor_goal", s.load_factor_goal()},
      {"r_body_error", vec(s.r_body_error())},
      {"chi_error", s.chi_error()},
      {"series_reset", all},
      {"series",
       {{"t", column(p, from, [](const TrackingPoint& x) { return x.t; })},
        {"load_factor", column(p, from, [](const TrackingPoint& x) { return x.n; })},
        {"load_factor_goal", column(p, from, [](const TrackingPoint& x) { return x.n_goal; })},
        {"position_error",
         column(p, from, [](const TrackingPoint& x) { return x.position_error; })},
        {"r_body_error",
         column(p, from, [](const TrackingPoint& x) { return json(x.r_body_error); })},
        {"chi_error", column(p, from, [](const TrackingPoint& x) { return x.chi_error; })}}}}
      .dump();
}

std::vector<ViewEvent> ViewModel::updates() {
  std::vector<ViewEvent> out;
  if (plan_unsent_) out.push_back({"plan", plan_json_});
  if (state_unsent_) out.push_back({"state", state_json(false)});
  if (status_unsent_) out.push_back({"tracking", tracking_json(false)});
  for (const std::string& service : health_unsent_) out.push_back({"health", health_[service]});
  plan_unsent_ = state_unsent_ = status_unsent_ = false;
  flown_.unsent = series_.unsent = 0;
  flown_.thinned = series_.thinned = false;
  health_unsent_.clear();
  return out;
}

std::vector<ViewEvent> ViewModel::snapshot() const {
  std::vector<ViewEvent> out;
  if (!plan_json_.empty()) out.push_back({"plan", plan_json_});
  if (has_state_) out.push_back({"state", state_json(true)});
  if (has_status_) out.push_back({"tracking", tracking_json(true)});
  for (const auto& [service, data] : health_) out.push_back({"health", data});
  return out;
}

template struct ThinnedSeries<std::array<double, 3>>;

}  // namespace helix::view
