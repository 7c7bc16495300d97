// The section IV-C baselines the compatibilized plan is compared with: trims switched instantly
// at the way-points (non-compatibilized), and the same trims joined by the cosine interpolation
// (70)-(71) over a support Δt. Selected with PlanOptions::mode; planned by Smoother::plan.
//
// Instant switching: at W_r the fastest level turn T_j of the arrival speed (largest |omega|) is
// flown for |Δχ|/|omega| on the arc tangent to both segments (xi = eta = (V/|omega|) tan(|Δχ|/2));
// a climb holds the fastest straight climb/descent trim for Δz/V_z from the segment start; speed
// changes are instant at the segment start. Cosine interpolation samples the same sequence with
// every invariant quantity blended by (70) over Δt centred on each switch (71); Δt must not exceed
// the shortest trim hold (the paper's 4.48 s limit), else the plan is rejected.
#pragma once

#include <span>

#include "smoother/smoother.hpp"

namespace helix::smoother {

// The largest support Δt of (70)-(71) the sequence allows: its shortest trim hold (the first and
// the last primitive count double: they are blended on one side only). A longer support would
// blend across a whole hold, making its coasting time negative. Infinity for one primitive.
double largest_cosine_support(std::span<const PlannedPrimitive> primitives);

}  // namespace helix::smoother
