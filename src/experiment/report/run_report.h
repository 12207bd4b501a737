#pragma once
// The outputs of a Table 1 run: table1.md, table1.csv, fig2.png and fig3.png in the run folder.
#include <filesystem>
#include <ostream>
#include <vector>

namespace pg::experiment {

// Evaluation results of checkpoint N live in <run>/eval/<N>/eval.csv.
std::filesystem::path evaluationFolder(const std::filesystem::path& run, int n);

// Reads what the run has (missing evaluations are reported as such) and writes the outputs.
// Returns the paths written.
std::vector<std::filesystem::path> writeRunReport(const std::filesystem::path& run, const std::vector<int>& checkpoints,
                                                  std::ostream& log);

}  // namespace pg::experiment
