#pragma once
// The usage lines of the experiment program: the program's own and one per command. A usage error
// prints the line of the command it is about, and --help begins with it.
#include <string>

namespace pg::experiment::cli {

inline constexpr const char* kProgramUsage =
    "usage: experiment play|learn|evaluate|table1|ablation|policies|report|merge|submit [options]   (experiment "
    "COMMAND --help for details)";

// The command's usage line; the program's for a name that is no command.
std::string usageOf(const std::string& command);

}  // namespace pg::experiment::cli
