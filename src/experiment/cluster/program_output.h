#pragma once
// Runs a program found in PATH (sbatch, squeue) and captures what it prints on stdout; its stderr
// goes to ours, so that the scheduler's own error messages reach the user unchanged.
#include <string>
#include <vector>

namespace pg::experiment {

struct ProgramOutput {
  int exit_code = -1;  // 127: the program could not be started
  std::string out;
};

ProgramOutput runForOutput(const std::vector<std::string>& argv);

}  // namespace pg::experiment
