#pragma once
// ablation.md and ablation.csv: one row per variant of an ablation, from what its folder holds.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/ablation/ablation_variants.h"

namespace pg::experiment {

std::vector<std::filesystem::path> writeAblationReport(const std::filesystem::path& out,
                                                       const std::vector<AblationVariant>& variants, int checkpoint);

}  // namespace pg::experiment
