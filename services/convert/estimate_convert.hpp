// IDL <-> libcore/estimator: the vehicle contract's sensor samples (idl/vehicle.idl) as the
// estimator's inputs, and its estimate as a StateEstimate with the covariance in the contract's
// layout (attitude rows as Euler 3-2-1 angles, every row labelled).
#pragma once

#include <cstdint>
#include <string>

#include "estimator/estimator.hpp"
#include "vehicle.h"

namespace helix::convert {

// The estimator's inputs from the sensor topics (vehicle_convert's from_idl gives the simulator's
// own samples): every field copied, the header included (vehicle id, schema version, stamp,
// sequence), so the estimator itself rejects and counts samples of other vehicles or versions.
estimator::ImuSample to_estimator(const helix::ImuSample& s);
estimator::GnssSample to_estimator(const helix::GnssSample& s);
estimator::HeadingSample to_estimator(const helix::HeadingSample& s);
estimator::AirDataSample to_estimator(const helix::AirDataSample& s);

helix::EstimatorStatus to_idl(estimator::Status status);

// Fills `out` from the estimator's estimate and covariance (stamp = the estimate's time,
// `sim_step` as given: the lock-step step answered). `out`'s sequences keep their storage, so
// refilling the same sample does not allocate once sized.
void to_idl(const estimator::Estimator& e, const std::string& vehicle_id, std::uint64_t sim_step,
            std::uint64_t sequence, helix::StateEstimate& out);

}  // namespace helix::convert
