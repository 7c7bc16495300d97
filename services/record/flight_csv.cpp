#include "flight_csv.hpp"

namespace helix::record {

void write_flight_header(std::ostream& out) {
  out << "t,n,e,d,n_goal,e_goal,d_goal";
  for (const char* name : control::kOutputNames) {
    out << ',' << name;
  }
  for (const char* name : control::kOutputNames) {
    out << ',' << name << "_goal";
  }
  out << ",load_factor,load_factor_goal,a1,b1,theta0_mr,theta0_tr,mode";
}

void write_flight_row(std::ostream& out, const FlightRow& s) {
  out << s.t << ',' << s.r_ned.x() << ',' << s.r_ned.y() << ',' << s.r_ned.z() << ','
      << s.r_goal.x() << ',' << s.r_goal.y() << ',' << s.r_goal.z();
  for (int i = 0; i < control::kOutputs; ++i) {
    out << ',' << s.y(i);
  }
  for (int i = 0; i < control::kOutputs; ++i) {
    out << ',' << s.y_goal(i);
  }
  out << ',' << s.load_factor << ',' << s.load_factor_goal << ',' << s.controls.a1 << ','
      << s.controls.b1 << ',' << s.controls.theta0_mr << ',' << s.controls.theta0_tr << ','
      << s.mode;
}

}  // namespace helix::record
