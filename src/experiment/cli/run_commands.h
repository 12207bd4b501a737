#pragma once
// Carries out a parsed command; returns the process exit code (0 done, 1 failed, 130 interrupted).
#include <iosfwd>

#include "experiment/cli/command_line.h"

namespace pg::experiment {

int runCommand(const Command& command, std::ostream& out, std::ostream& log);

}  // namespace pg::experiment
