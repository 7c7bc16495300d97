#include "recording_export.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "common_convert.hpp"
#include "control.h"
#include "controlPubSubTypes.h"
#include "control_convert.hpp"
#include "flight/flight_csv.hpp"
#include "helix_dds/cdr.hpp"
#include "planning.h"
#include "planningPubSubTypes.h"
#include "vehicle.h"
#include "vehiclePubSubTypes.h"
#include "vehicle_convert.hpp"

namespace helix::record {

namespace {

RecordingInfo read_info(RecordingReader& reader) {
  RecordingInfo info;
  info.header = reader.header();
  for (const RecordingTopic& t : info.header.topics) {
    TopicSummary s;
    s.topic = t;
    info.topics.push_back(s);
  }
  Record r;
  while (reader.next(r)) {
    TopicSummary& s = info.topics[r.topic];
    if (s.count == 0) {
      s.first_ns = r.receive_ns;
    }
    s.last_ns = r.receive_ns;
    ++s.count;
    s.bytes += r.payload.size();
    if (info.records == 0) {
      info.first_ns = r.receive_ns;
    }
    info.first_ns = std::min(info.first_ns, r.receive_ns);
    info.last_ns = std::max(info.last_ns, r.receive_ns);
    ++info.records;
  }
  info.warning = reader.warning;
  return info;
}

double seconds(const helix::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

const char* mode_name(helix::ControlMode mode) {
  switch (mode) {
    case helix::CONTROL_MODE_IDLE:
      return "idle";
    case helix::CONTROL_MODE_MANUAL:
      return "manual";
    case helix::CONTROL_MODE_TRIM_HOLD:
      return "trim_hold";
    case helix::CONTROL_MODE_TRACKING:
      return "tracking";
    case helix::CONTROL_MODE_FAILSAFE:
      return "failsafe";
  }
  return "unknown";
}

control::OutputVector outputs(const helix::TrackingOutputs& y) {
  control::OutputVector v;
  v << y.speed(), y.v_body_y(), y.climb_rate(), y.p(), y.q(), y.turn_rate(), y.phi(), y.theta();
  return v;
}

// A decoded topic: its samples (schema version and vehicle checked later) and receive times.
template <class PubSubType>
struct Decoded {
  explicit Decoded(std::string topic) : name(std::move(topic)) {}
  std::string name;
  std::vector<typename PubSubType::type> samples;
  std::vector<std::int64_t> receive_ns;
  std::uint64_t undecodable = 0, other_schema = 0;

  void add(const Record& r) {
    typename PubSubType::type s;
    if (!dds::decode<PubSubType>(r.payload, s)) {
      ++undecodable;
    } else if (s.schema_version() != helix::SCHEMA_VERSION) {
      ++other_schema;
    } else {
      samples.push_back(std::move(s));
      receive_ns.push_back(r.receive_ns);
    }
  }
  void report(std::vector<std::string>& warnings) const {
    if (undecodable > 0) {
      warnings.push_back(name + ": " + std::to_string(undecodable) + " samples not decodable");
    }
    if (other_schema > 0) {
      warnings.push_back(name + ": " + std::to_string(other_schema) +
                         " samples of another schema version skipped");
    }
  }
};

class Csv {
 public:
  Csv(const std::filesystem::path& path, const std::string& header) : path_(path.string()) {
    out_.open(path_);
    out_ << header << '\n' << std::setprecision(17);
  }
  std::ofstream& row() {
    ++rows_;
    return out_;
  }
  ExportedFile close() {
    out_.close();
    return {path_, rows_};
  }
  bool ok() const { return static_cast<bool>(out_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::uint64_t rows_ = 0;
};

void put(std::ostream& o, const helix::Vec3& v) {
  o << ',' << v.x() << ',' << v.y() << ',' << v.z();
}
void put(std::ostream& o, const helix::Controls& u) {
  o << ',' << u.a1() << ',' << u.b1() << ',' << u.theta0_mr() << ',' << u.theta0_tr();
}
void put(std::ostream& o, const helix::Euler321& a) {
  o << ',' << a.phi() << ',' << a.theta() << ',' << a.psi();
}
void put(std::ostream& o, const helix::TrackingOutputs& y) {
  const control::OutputVector v = outputs(y);
  for (int i = 0; i < control::kOutputs; ++i) {
    o << ',' << v(i);
  }
}
std::string columns(const std::string& suffix) {
  std::string s;
  for (const char* name : control::kOutputNames) {
    s.append(",").append(name).append(suffix);
  }
  return s;
}

// y of a state estimate (its rates and angles are what the controller's y copies).
control::OutputVector estimate_outputs(const helix::StateEstimate& e) {
  const kinematics::Vec3<double> v_body = convert::from_idl(e.v_body());
  return control::tracking_outputs(v_body, convert::from_idl(e.omega_body()),
                                   convert::from_idl(e.attitude()),
                                   control::speed_direction(v_body));
}

// How far y is from the y a TrackingStatus carries, on p, q, phi, theta (copied from the feedback
// unchanged, unlike the speed, taken along the goal's direction).
double feedback_distance(const control::OutputVector& y, const helix::TrackingOutputs& status) {
  const control::OutputVector s = outputs(status);
  double d = 0.0;
  for (int i : {3, 4, 6, 7}) {
    d += std::abs(y(i) - s(i));
  }
  return d;
}

template <class Sample>
bool of_vehicle(const Sample& s, const std::string& vehicle_id) {
  return s.vehicle_id().to_string() == vehicle_id;
}

}  // namespace

RecordingInfo recording_info(const std::string& path) {
  RecordingReader reader(path);
  if (!reader.ok()) {
    RecordingInfo info;
    info.reason = reader.reason;
    return info;
  }
  return read_info(reader);
}

namespace {

// The topics the export reads, decoded.
struct Topics {
  Decoded<helix::VehicleStatePubSubType> states{helix::TOPIC_VEHICLE_STATE};
  Decoded<helix::StateEstimatePubSubType> estimates{helix::TOPIC_STATE_ESTIMATE};
  Decoded<helix::TrackingStatusPubSubType> statuses{helix::TOPIC_TRACKING_STATUS};
  Decoded<helix::ActuatorCommandPubSubType> commands{helix::TOPIC_ACTUATOR_COMMAND};
  Decoded<helix::PlannedTrajectoryPubSubType> plans{helix::TOPIC_PLANNED_TRAJECTORY};
};

// Every record of the topics recorded with this helix's type and schema version, decoded; a
// warning for each topic recorded otherwise and for the samples that could not be decoded.
void decode(RecordingReader& reader, Topics& t, std::vector<std::string>& warnings) {
  std::map<std::uint32_t, std::function<void(const Record&)>> decoders;  // topic index -> decoder
  const auto& topics = reader.header().topics;
  auto wire = [&](auto& decoded, const char* type) {
    for (std::uint32_t i = 0; i < topics.size(); ++i) {
      if (topics[i].name != decoded.name) {
        continue;
      }
      if (topics[i].type != type || topics[i].schema_version != helix::SCHEMA_VERSION) {
        warnings.push_back(decoded.name + ": recorded as " + topics[i].type + " schema version " +
                           std::to_string(topics[i].schema_version) + ", this helix reads " + type +
                           " version " + std::to_string(helix::SCHEMA_VERSION) + ": not exported");
      } else {
        decoders[i] = [&decoded](const Record& r) { decoded.add(r); };
      }
    }
  };
  wire(t.states, "helix::VehicleState");
  wire(t.estimates, "helix::StateEstimate");
  wire(t.statuses, "helix::TrackingStatus");
  wire(t.commands, "helix::ActuatorCommand");
  wire(t.plans, "helix::PlannedTrajectory");
  Record r;
  while (reader.next(r)) {
    if (auto it = decoders.find(r.topic); it != decoders.end()) {
      it->second(r);
    }
  }
  if (!reader.warning.empty()) {
    warnings.push_back(reader.warning);
  }
  t.states.report(warnings);
  t.estimates.report(warnings);
  t.statuses.report(warnings);
  t.commands.report(warnings);
  t.plans.report(warnings);
}

// The vehicle to export: the one asked for, else the only one with truth or tracking samples;
// "" and the reason in `result` when there are several or none.
std::string choose_vehicle(const Topics& t, const std::string& path, const std::string& asked,
                           ExportResult& result) {
  if (!asked.empty()) {
    return asked;
  }
  std::set<std::string> ids;
  for (const auto& s : t.states.samples) {
    ids.insert(s.vehicle_id().to_string());
  }
  for (const auto& s : t.statuses.samples) {
    ids.insert(s.vehicle_id().to_string());
  }
  if (ids.size() > 1) {
    std::string list;
    for (const auto& id : ids) {
      list += (list.empty() ? "" : ", ") + id;
    }
    result.reason =
        path + ": samples of several vehicles (" + list + "): choose one with --vehicle-id";
    return "";
  }
  if (ids.empty()) {
    result.reason = path + ": no vehicle_state or tracking_status sample to export";
    return "";
  }
  return *ids.begin();
}

// Seconds since the recording's start of a receive time.
struct ReceiveTime {
  double start = 0.0;
  double operator()(std::int64_t ns) const { return ns * 1e-9 - start; }
};

// vehicle_state.csv; returns the truth per sim step (the first sample of each step: a repeated
// step is a second run).
std::map<std::uint64_t, const helix::VehicleState*> write_states(
    const Decoded<helix::VehicleStatePubSubType>& states, const std::string& id, ReceiveTime at,
    Csv& csv, std::vector<std::string>& warnings) {
  std::map<std::uint64_t, const helix::VehicleState*> truth;
  std::uint64_t repeated = 0;
  for (std::size_t i = 0; i < states.samples.size(); ++i) {
    const auto& s = states.samples[i];
    if (!of_vehicle(s, id)) {
      continue;
    }
    auto& o = csv.row();
    o << seconds(s.stamp()) << ',' << s.sim_step();
    put(o, s.r_ned());
    put(o, s.v_ned());
    put(o, s.v_body());
    put(o, s.omega_body());
    put(o, s.attitude());
    put(o, s.controls());
    o << ',' << s.load_factor();
    put(o, s.wind_ned());
    o << ',' << at(states.receive_ns[i]) << '\n';
    if (!truth.emplace(s.sim_step(), &s).second) {
      ++repeated;
    }
  }
  if (repeated > 0) {
    warnings.push_back(std::string(helix::TOPIC_VEHICLE_STATE) + ": " + std::to_string(repeated) +
                       " sim steps recorded twice (several runs?): flight.csv joins the first");
  }
  return truth;
}

// state_estimate.csv; returns the estimate per sim step.
std::map<std::uint64_t, const helix::StateEstimate*> write_estimates(
    const Decoded<helix::StateEstimatePubSubType>& estimates, const std::string& id, ReceiveTime at,
    Csv& csv) {
  std::map<std::uint64_t, const helix::StateEstimate*> estimate_at;
  for (std::size_t i = 0; i < estimates.samples.size(); ++i) {
    const auto& s = estimates.samples[i];
    if (!of_vehicle(s, id)) {
      continue;
    }
    auto& o = csv.row();
    o << seconds(s.stamp()) << ',' << s.sim_step() << ',' << static_cast<int>(s.status());
    put(o, s.r_ned());
    put(o, s.v_ned());
    put(o, s.omega_body());
    put(o, s.attitude());
    o << ',' << s.load_factor();
    put(o, s.wind_ned());
    o << ',' << at(estimates.receive_ns[i]) << '\n';
    estimate_at.emplace(s.sim_step(), &s);
  }
  return estimate_at;
}

// One row of flight.csv: the tracking status of a step joined with that step's truth and, when
// the controller flew on it, its estimate.
flight::FlightSample flight_sample(const helix::TrackingStatus& s, const helix::VehicleState& truth,
                                   const helix::StateEstimate* estimate) {
  const sim::Truth x = convert::from_idl(truth);
  const control::OutputVector y_truth =
      control::tracking_outputs(x.state.v_body, x.state.omega_body, x.state.attitude,
                                control::speed_direction(x.state.v_body));
  // r* = r - (r - r*) with r of the feedback the controller used: the step's estimate when the
  // status's y matches it better than the truth's, else the truth (truth feedback).
  const bool on_estimate =
      estimate != nullptr && feedback_distance(estimate_outputs(*estimate), s.outputs()) <
                                 feedback_distance(y_truth, s.outputs());
  const kinematics::Vec3<double> r_feedback =
      on_estimate ? convert::from_idl(estimate->r_ned()) : x.state.r_ned;
  flight::FlightSample row;
  row.t = x.time;
  row.r_ned = x.state.r_ned;
  row.r_goal = r_feedback - convert::from_idl(s.r_ned_error());
  row.y = y_truth;
  row.y_goal = outputs(s.outputs_goal());
  row.load_factor = x.load_factor;
  row.load_factor_goal = s.load_factor_goal();
  row.controls = convert::from_idl(s.controls());
  row.controls_goal = convert::from_idl(s.controls_goal());
  row.mode = convert::from_idl(s.control_mode());
  row.trajectory_complete = s.trajectory_complete();
  row.scored = row.mode == control::ControlMode::kTracking && !row.trajectory_complete;
  // 0 on truth feedback, as in-process: the estimator is then outside the loop, and which of
  // its estimates the recording holds depends on the machine's load.
  row.estimate_error =
      on_estimate ? (convert::from_idl(estimate->r_ned()) - x.state.r_ned).norm() : 0.0;
  return row;
}

// tracking_status.csv; returns the flight's samples (flight.csv), each status joined with the
// truth of its sim step, a repeated step kept once.
std::vector<flight::FlightSample> write_statuses(
    const Decoded<helix::TrackingStatusPubSubType>& statuses, const std::string& id, ReceiveTime at,
    const std::map<std::uint64_t, const helix::VehicleState*>& truth,
    const std::map<std::uint64_t, const helix::StateEstimate*>& estimate_at, Csv& csv,
    std::vector<std::string>& warnings) {
  std::vector<flight::FlightSample> flown;
  std::uint64_t unjoined = 0;
  for (std::size_t i = 0; i < statuses.samples.size(); ++i) {
    const auto& s = statuses.samples[i];
    if (!of_vehicle(s, id)) {
      continue;
    }
    auto& o = csv.row();
    o << seconds(s.stamp()) << ',' << s.sim_step() << ',' << mode_name(s.control_mode()) << ','
      << s.trajectory_request_id() << ',' << (s.trajectory_complete() ? 1 : 0);
    put(o, s.outputs());
    put(o, s.outputs_goal());
    put(o, s.r_ned_error());
    o << ',' << s.chi_error() << ',' << s.goal_t() << ',' << s.load_factor() << ','
      << s.load_factor_goal();
    put(o, s.controls());
    put(o, s.controls_goal());
    o << ',' << at(statuses.receive_ns[i]) << '\n';
    const auto t = truth.find(s.sim_step());
    if (t == truth.end()) {
      ++unjoined;
      continue;
    }
    const auto e = estimate_at.find(s.sim_step());
    const flight::FlightSample row =
        flight_sample(s, *t->second, e == estimate_at.end() ? nullptr : e->second);
    if (!flown.empty() && !(row.t > flown.back().t)) continue;  // a repeated step: kept once
    flown.push_back(row);
  }
  if (unjoined > 0) {
    warnings.push_back(std::string(helix::TOPIC_TRACKING_STATUS) + ": " + std::to_string(unjoined) +
                       " samples without the vehicle_state of their sim step: not in flight.csv");
  }
  return flown;
}

// actuator_command.csv.
void write_commands(const Decoded<helix::ActuatorCommandPubSubType>& commands,
                    const std::string& id, ReceiveTime at, Csv& csv) {
  for (std::size_t i = 0; i < commands.samples.size(); ++i) {
    const auto& s = commands.samples[i];
    if (!of_vehicle(s, id)) {
      continue;
    }
    auto& o = csv.row();
    o << seconds(s.stamp()) << ',' << s.sim_step() << ',' << mode_name(s.control_mode());
    put(o, s.controls());
    o << ',' << at(commands.receive_ns[i]) << '\n';
  }
}

// planned_trajectory.csv: every goal sample of every plan of the vehicle.
void write_plans(const Decoded<helix::PlannedTrajectoryPubSubType>& plans, const std::string& id,
                 Csv& csv) {
  for (const auto& p : plans.samples) {
    if (!of_vehicle(p, id)) {
      continue;
    }
    for (const helix::GoalSample& g : p.samples()) {
      auto& o = csv.row();
      o << p.request_id() << ',' << static_cast<int>(p.planning_mode()) << ',' << g.t();
      put(o, g.r_ned());
      put(o, g.v_ned());
      put(o, g.omega_body());
      put(o, g.attitude());
      put(o, g.controls());
      o << ',' << g.load_factor() << ',' << g.primitive_index() << '\n';
    }
  }
}

}  // namespace

ExportResult export_recording(const std::string& path, const std::string& out_dir,
                              const std::string& vehicle_id) {
  ExportResult result;
  RecordingReader reader(path);
  if (!reader.ok()) {
    result.reason = reader.reason;
    return result;
  }
  Topics topics;
  decode(reader, topics, result.warnings);
  result.vehicle_id = choose_vehicle(topics, path, vehicle_id, result);
  if (result.vehicle_id.empty()) {
    return result;
  }
  const std::string& id = result.vehicle_id;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    result.reason = out_dir + ": cannot create the directory: " + ec.message();
    return result;
  }
  const std::filesystem::path dir(out_dir);
  const ReceiveTime at{reader.header().start_ns * 1e-9};

  Csv vs(dir / "vehicle_state.csv",
         "t,sim_step,n,e,d,v_n,v_e,v_d,v_body_x,v_body_y,v_body_z,p,q,r,phi,theta,psi,a1,b1,"
         "theta0_mr,theta0_tr,load_factor,wind_n,wind_e,wind_d,receive_time");
  const auto truth = write_states(topics.states, id, at, vs, result.warnings);
  Csv se(dir / "state_estimate.csv",
         "t,sim_step,status,n,e,d,v_n,v_e,v_d,p,q,r,phi,theta,psi,load_factor,wind_n,wind_e,"
         "wind_d,receive_time");
  const auto estimate_at = write_estimates(topics.estimates, id, at, se);
  Csv ts(dir / "tracking_status.csv",
         "t,sim_step,mode,trajectory_request_id,trajectory_complete" + columns("") +
             columns("_goal") +
             ",error_n,error_e,error_d,chi_error,goal_t,load_factor,"
             "load_factor_goal,a1,b1,theta0_mr,theta0_tr,a1_goal,b1_goal,theta0_mr_goal,"
             "theta0_tr_goal,receive_time");
  const std::vector<flight::FlightSample> flown =
      write_statuses(topics.statuses, id, at, truth, estimate_at, ts, result.warnings);
  const std::filesystem::path flight_path = dir / "flight.csv";
  {
    std::ofstream f(flight_path);
    f << flight::write_flight_csv(flown);
    if (!f) {
      result.reason = flight_path.string() + ": cannot write";
      return result;
    }
  }
  Csv ac(dir / "actuator_command.csv", "t,sim_step,mode,a1,b1,theta0_mr,theta0_tr,receive_time");
  write_commands(topics.commands, id, at, ac);
  Csv pt(dir / "planned_trajectory.csv",
         "request_id,planning_mode,t,n,e,d,v_n,v_e,v_d,p,q,r,phi,theta,psi,a1,b1,"
         "theta0_mr,theta0_tr,load_factor,primitive_index");
  write_plans(topics.plans, id, pt);
  for (Csv* c : {&vs, &se, &ts, &ac, &pt}) {
    if (!c->ok()) {
      result.reason = c->path() + ": cannot write";
      return result;
    }
    result.files.push_back(c->close());
  }
  result.files.push_back({flight_path.string(), flown.size()});
  return result;
}

}  // namespace helix::record
