// The only Jet<16> instantiation of the model: f(X), df/dX and the path outputs.
#include "primitives/dynamics_jacobian.hpp"

#include <ceres/jet.h>

#include <array>

namespace helix::primitives {
namespace {
using Jet = ceres::Jet<double, kNz>;

std::array<Jet, kNz> seeded(const StateVec& z) {
  std::array<Jet, kNz> zj;
  for (int i = 0; i < kNz; ++i) zj[static_cast<std::size_t>(i)] = Jet(z(i), i);
  return zj;
}
}  // namespace

RhsVec rhs(const vehicle::VehicleParams& p, const vehicle::Environment& env, const StateVec& z,
           RhsJacobian* jacobian) {
  RhsVec f;
  if (jacobian == nullptr) {
    vehicle_rates<double>(p, env, z.data(), f.data(), nullptr);
    return f;
  }
  const std::array<Jet, kNz> zj = seeded(z);
  std::array<Jet, kNx> fj;
  vehicle_rates<Jet>(p, env, zj.data(), fj.data(), nullptr);
  for (int i = 0; i < kNx; ++i) {
    f(i) = fj[static_cast<std::size_t>(i)].a;
    jacobian->row(i) = fj[static_cast<std::size_t>(i)].v.transpose();
  }
  return f;
}

PathOutputs path_outputs(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                         const StateVec& z, bool gradients) {
  PathOutputs o;
  if (!gradients) {
    vehicle::Outputs<double> out;
    RhsVec f;
    vehicle_rates<double>(p, env, z.data(), f.data(), &out);
    o.load_factor = out.load_factor;
    o.power_ratio = out.power_required / out.power_available;
    return o;
  }
  const std::array<Jet, kNz> zj = seeded(z);
  std::array<Jet, kNx> fj;
  vehicle::Outputs<Jet> out;
  vehicle_rates<Jet>(p, env, zj.data(), fj.data(), &out);
  const Jet ratio = out.power_required / out.power_available;
  o.load_factor = out.load_factor.a;
  o.power_ratio = ratio.a;
  o.d_load_factor = out.load_factor.v.transpose();
  o.d_power_ratio = ratio.v.transpose();
  return o;
}

ModelEvaluation evaluate_model(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                               const StateVec& z, bool derivatives) {
  ModelEvaluation e;
  if (!derivatives) {
    vehicle::Outputs<double> out;
    vehicle_rates<double>(p, env, z.data(), e.f.data(), &out);
    e.path.load_factor = out.load_factor;
    e.path.power_ratio = out.power_required / out.power_available;
    return e;
  }
  const std::array<Jet, kNz> zj = seeded(z);
  std::array<Jet, kNx> fj;
  vehicle::Outputs<Jet> out;
  vehicle_rates<Jet>(p, env, zj.data(), fj.data(), &out);
  for (int i = 0; i < kNx; ++i) {
    e.f(i) = fj[static_cast<std::size_t>(i)].a;
    e.jacobian.row(i) = fj[static_cast<std::size_t>(i)].v.transpose();
  }
  const Jet ratio = out.power_required / out.power_available;
  e.path.load_factor = out.load_factor.a;
  e.path.power_ratio = ratio.a;
  e.path.d_load_factor = out.load_factor.v.transpose();
  e.path.d_power_ratio = ratio.v.transpose();
  return e;
}

}  // namespace helix::primitives
