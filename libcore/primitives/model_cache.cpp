#include "primitives/model_cache.hpp"

#include <bit>
#include <cstdint>

namespace helix::primitives {

namespace {

// A hash of the state's 16 doubles' bits (splitmix64's finalizer per word).
std::uint64_t hash_of(const StateVec& z) {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (int i = 0; i < kNz; ++i) {
    h ^= std::bit_cast<std::uint64_t>(z(i)) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
    h ^= h >> 31;
  }
  return h;
}

// The same bits (not ==: -0.0 and 0.0 can give different answers, and NaN is never equal).
bool same_bits(const StateVec& a, const StateVec& b) {
  for (int i = 0; i < kNz; ++i) {
    if (std::bit_cast<std::uint64_t>(a(i)) != std::bit_cast<std::uint64_t>(b(i))) return false;
  }
  return true;
}

}  // namespace

ModelCache::ModelCache(const vehicle::VehicleParams* p, const vehicle::Environment& env,
                       std::size_t slots)
    : p_(p), env_(env), values_(slots == 0 ? 1 : slots), derivatives_(slots == 0 ? 1 : slots) {}

const ModelEvaluation& ModelCache::at(const StateVec& z, bool derivatives) {
  ++requests_;
  std::vector<Entry>& table = derivatives ? derivatives_ : values_;
  Entry& e = table[hash_of(z) % table.size()];
  if (!e.valid || !same_bits(e.z, z)) {
    e.z = z;
    e.value = evaluate_model(*p_, env_, z, derivatives);
    e.valid = true;
    ++evaluations_;
  }
  return e.value;
}

RhsVec ModelCache::rhs(const StateVec& z, RhsJacobian* jacobian) {
  const ModelEvaluation& e = at(z, jacobian != nullptr);
  if (jacobian != nullptr) *jacobian = e.jacobian;
  return e.f;
}

PathOutputs ModelCache::path_outputs(const StateVec& z, bool gradients) {
  const ModelEvaluation& e = at(z, gradients);
  if (gradients) return e.path;
  PathOutputs o;
  o.load_factor = e.path.load_factor;
  o.power_ratio = e.path.power_ratio;
  return o;
}

}  // namespace helix::primitives
