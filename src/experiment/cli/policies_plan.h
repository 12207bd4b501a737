#pragma once
// The policy map a policies command stands for. The whole map and each of its cluster jobs play from
// this, so that they play the same games.
#include "experiment/cli/command_line.h"
#include "experiment/policies/policy_map.h"

namespace pg::experiment {

PolicyMapConfig policyMapConfig(const PoliciesCommand& c);

}  // namespace pg::experiment
