#pragma once
// Shared by the fault tests: start the project's programs as child processes, wait for them with a
// limit, read what they wrote. Everything on loopback and on free ports.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pg::faults {

using Clock = std::chrono::steady_clock;

// A UDP port nobody uses right now (bound and released).
int freeUdpPort();

// Starts `args` (argv[0] a path) with stdout and stderr into `output`; -1 on failure.
pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& output);

// The exit code (128 + signal when killed), or nullopt when `pid` still runs at `deadline`.
std::optional<int> waitUntil(pid_t pid, Clock::time_point deadline);

// SIGKILL and reap, for clean-up.
void killAndReap(pid_t pid);

std::string readFile(const std::filesystem::path& path);

// Number of lines starting with `prefix` in `path` (0 when it does not exist).
int countLinesStartingWith(const std::filesystem::path& path, const std::string& prefix);

// Waits until `path` has at least `lines` lines starting with `prefix`; false at `deadline`.
bool waitForLines(const std::filesystem::path& path, const std::string& prefix, int lines, Clock::time_point deadline);

std::filesystem::path binDir();
std::filesystem::path sourceDir();
bool programsBuilt(const std::vector<std::string>& names);

// A fresh folder under the temporary directory, named after the test and this process.
std::filesystem::path testDir(const std::string& name);

// The server options of a short synch game (auto mode, no extra time) on `port` (coach ports free).
std::vector<std::string> synchServerArgs(int port, const std::filesystem::path& log_dir, double half_time, int seed);

// The arguments of player `unum` of `team` (conf from the source tree, --server-timeout as given).
// Every player of a team gets the same --seed: it draws from seed + 7919 * the number the server gave
// it, so the game does not depend on which process got which number.
std::vector<std::string> playerArgs(int port, const std::string& team, int unum, const std::string& policy,
                                    const std::filesystem::path& weights, double server_timeout_s);

// Starts the 11 players of `team` one after the other, each once the previous one has its number
// ("connected as" in its output `dir`/TEAM-N.out; 10 s at most), the goalkeeper first.
std::vector<pid_t> startTeam(int port, const std::string& team, const std::string& policy,
                             const std::filesystem::path& weights, double server_timeout_s,
                             const std::filesystem::path& dir);

}  // namespace pg::faults
