#pragma once
// What the parsers of the commands share: the options of every game-playing command, the parsing of
// a command's own options, and its --help text.
#include <boost/program_options.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/cli/command_line.h"
#include "experiment/series/profile_file.h"
#include "experiment/series/server_era.h"

namespace pg::experiment::cli {

// Relative paths come back absolute: the children run in the project root.
std::filesystem::path absolutePath(const std::string& path);

// The options every game-playing command has (--server, --player, --profile, --era ...), as given.
struct GameOptionValues {
  std::string server, player, root;
  double half_time = 0.0;
  long timeout = 0;
  std::vector<std::string> server_args, player_args;
  bool keep_text_logs = false;
  bool no_gzip = false;
  bool html = false;
  int attempts = 2;
  std::string profile = kDefaultProfile;
  std::string era = kDefaultEra;
};

void addGameOptions(boost::program_options::options_description& d, GameOptionValues& v);

// The given values checked and bound into a GameSettings; the programs default to those beside
// this program, the folder to the project root.
GameSettings toSettings(const GameOptionValues& v, const InstallPaths& install);

// The help line of --reward, which learn, table1 and ablation share.
inline constexpr const char* kRewardHelp =
    "reward rule of the learners: inverse_length (the paper's -1/L, the default), remaining_length, territory "
    "or goal (docs/learning-signal.md)";

// The default --jobs of table1, ablation and policies.
int defaultTable1Jobs();

// `args` parsed against `d` (and the positional options, if any); notifies the bound values.
boost::program_options::variables_map parseOptions(
    const std::vector<std::string>& args, const boost::program_options::options_description& d,
    const boost::program_options::positional_options_description* positional = nullptr);

// --help anywhere among the arguments: it wins over every other option, even a bad one.
bool asksForHelp(const std::vector<std::string>& args);

// The command's usage line, then its options.
std::string helpOf(const std::string& command, const boost::program_options::options_description& d);

}  // namespace pg::experiment::cli
