#include "experiment/cli/policies_plan.h"

namespace pg::experiment {

PolicyMapConfig policyMapConfig(const PoliciesCommand& c) {
  PolicyMapConfig config;
  static_cast<GreedyPlay&>(config) = c;
  config.out = c.out;
  config.policies = c.policies;
  return config;
}

}  // namespace pg::experiment
