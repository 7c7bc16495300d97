// IDL <-> libcore/estimator: the vehicle contract's sensor samples (idl/vehicle.idl) as the
// estimator's inputs, and its estimate as a StateEstimate with the covariance in the contract's
// layout (attitude rows as Euler 3-2-1 angles, every row labelled).
#pragma once

#include <cstdint>
#include <string>

#include "estimator/estimator.hpp"
#include "vehicle.h"

namespace helix::convert {

// Every field copied, the header included (vehicle id, schema version, stamp, sequence), so the
// estimator itself rejects and counts samples of other vehicles or contract versions.
estimator::ImuSample from_idl(const helix::ImuSample& s);
estimator::GnssSample from_idl(const helix::GnssSample& s);
estimator::HeadingSample from_idl(const helix::HeadingSample& s);
estimator::AirDataSample from_idl(const helix::AirDataSample& s);

helix::EstimatorStatus to_idl(estimator::Status status);

// Fills `out` from the estimator's estimate and covariance (stamp = the estimate's time,
// `sim_step` as given: the lock-step step answered). `out`'s sequences keep their storage, so
// refilling the same sample does not allocate once sized.
void to_idl(const estimator::Estimator& e, const std::string& vehicle_id, std::uint64_t sim_step,
            std::uint64_t sequence, helix::StateEstimate& out);

}  // namespace helix::convert
