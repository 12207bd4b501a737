#include "experiment/cli/policies_plan.h"

namespace pg::experiment {

PolicyMapConfig policyMapConfig(const PoliciesCommand& c) {
  PolicyMapConfig config;
  config.out = c.out;
  config.policies = c.policies;
  config.games = c.games;
  config.jobs = c.jobs;
  config.seed = c.seed;
  config.temperature = c.temperature;
  config.game = c.game;
  return config;
}

}  // namespace pg::experiment
