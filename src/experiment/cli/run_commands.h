#pragma once
// Carries out a parsed command; returns the process exit code (0 done, 1 failed, 130 interrupted).
#include <functional>
#include <iosfwd>

#include "experiment/cli/command_line.h"

namespace pg::experiment {

// Throws std::runtime_error when the games of `game` cannot start: the server or player program is
// missing or not executable, the profile is not a readable file, or the era file is bad. A command
// makes it once, before its first game, so that a bad setting costs no game.
void requirePrograms(const GameSettings& game);

// What a command runs for that check: requirePrograms, or a stand-in that counts the checks.
using ProgramCheck = std::function<void(const GameSettings&)>;

int runCommand(const Command& command, std::ostream& out, std::ostream& log);
int runCommand(const Command& command, std::ostream& out, std::ostream& log, const ProgramCheck& check_programs);

}  // namespace pg::experiment
