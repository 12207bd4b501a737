#pragma once
// The experiment command line as the CLI tests parse it: a fixed, made-up install (no file is read
// through it) and the usage error of a refused command line, shared so that every test file parses
// the same way.
#include <string>
#include <variant>
#include <vector>

#include "experiment/cli/command_line.h"

namespace pg::experiment {

inline const InstallPaths kInstall{"/opt/pg/build/bin", "/opt/pg"};

inline Command parse(std::vector<std::string> args) { return parseCommandLine(args, kInstall); }

// The refusal's message, or "(no error)" when the line was taken.
inline std::string errorOf(const Command& c) {
  const auto* e = std::get_if<UsageError>(&c);
  return e ? e->message : std::string("(no error)");
}

}  // namespace pg::experiment
