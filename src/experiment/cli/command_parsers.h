#pragma once
// One parser per command, each in the file of its family: game_command_parsers.cpp (play, learn,
// evaluate, merge), table1_command_parsers.cpp (table1, ablation, report), policies_command_parser.cpp
// and submit_command_parser.cpp. A parser returns the command or its HelpText, and throws
// ParseFailure or a boost::program_options::error for bad input (parseCommandLine reports them).
#include <string>
#include <vector>

#include "experiment/cli/command_line.h"

namespace pg::experiment::cli {

Command parsePlay(const std::vector<std::string>& args, const InstallPaths& install);
Command parseLearn(const std::vector<std::string>& args, const InstallPaths& install);
Command parseEvaluate(const std::vector<std::string>& args, const InstallPaths& install);
Command parseMerge(const std::vector<std::string>& args);

Command parseTable1(const std::vector<std::string>& args, const InstallPaths& install);
Command parseAblation(const std::vector<std::string>& args, const InstallPaths& install);
Command parseReport(const std::vector<std::string>& args);

Command parsePolicies(const std::vector<std::string>& args, const InstallPaths& install);

Command parseSubmit(const std::vector<std::string>& args, const InstallPaths& install);

}  // namespace pg::experiment::cli
