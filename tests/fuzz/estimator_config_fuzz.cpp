// The estimator configuration (libcore/estimator/estimator_config): any text is a configuration
// an Estimator accepts, or an EstimatorConfigError naming the field.
#include "estimator/estimator.hpp"
#include "estimator/estimator_config.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  estimator::EstimatorConfig config;
  try {
    config = estimator::parse_estimator_config(fuzz::text_of(data, size), "fuzz.yaml");
  } catch (const estimator::EstimatorConfigError&) {
    return 0;
  }
  try {
    estimator::Estimator accepted(config);
  } catch (const estimator::EstimatorConfigError& e) {
    fuzz::broken(std::string("a parsed configuration is refused by the estimator: ") + e.what());
  }
  return 0;
}
