#include "experiment/cli/common_options.h"

#include <algorithm>
#include <sstream>
#include <thread>

#include "experiment/cli/command_usage.h"
#include "experiment/cli/option_checks.h"

namespace pg::experiment::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

fs::path absolutePath(const std::string& path) { return fs::absolute(fs::path(path)).lexically_normal(); }

void addGameOptions(po::options_description& d, GameOptionValues& v) {
  d.add_options()
      ("server", po::value(&v.server), "server program (default: soccer_server next to experiment; a path to a "
                                       "real rcssserver works too)")
      ("player", po::value(&v.player), "player program (default: player next to experiment)")
      ("root", po::value(&v.root), "project folder the children run in (conf/ is read there)")
      ("half-time", po::value(&v.half_time), "server::half_time in seconds (default: the server's, 300)")
      ("timeout", po::value(&v.timeout), "wall-clock limit per game in seconds (default: from half_time)")
      ("server-arg", po::value(&v.server_args)->composing(), "extra server argument, e.g. server::coach=false")
      ("player-arg", po::value(&v.player_args)->composing(), "extra argument for every player")
      ("keep-text-logs", po::bool_switch(&v.keep_text_logs), "keep the .rcl of series games")
      ("no-gzip", po::bool_switch(&v.no_gzip), "leave the .rcg of series games uncompressed")
      ("html", po::bool_switch(&v.html), "write game.html, a replay page (scripts/view.sh), beside each series game's log")
      ("attempts", po::value(&v.attempts), "times a failing game is tried (default 2)")
      ("profile", po::value(&v.profile), "base-team profile of both teams: a name in conf/profiles (uva2003, "
                                         "passgrad) or a file (default uva2003, the paper's base team)")
      ("era", po::value(&v.era), "server era: a name in conf/server (rcssserver-13, the paper's time, the default; "
                                 "rcssserver-19, the server's own defaults) or a file; its parameters come before "
                                 "--server-arg");
}

GameSettings toSettings(const GameOptionValues& v, const InstallPaths& install) {
  GameSettings s;
  s.server = v.server.empty() ? install.bin_dir / "soccer_server" : absolutePath(v.server);
  s.player = v.player.empty() ? install.bin_dir / "player" : absolutePath(v.player);
  s.working_dir = v.root.empty() ? install.root : absolutePath(v.root);
  // Not positiveIfGiven: a NaN half time is passed on, as it always was.
  if (v.half_time != 0.0) {
    if (v.half_time < 0.0) throw ParseFailure{"--half-time must be positive"};
    s.half_time = v.half_time;
  }
  if (v.timeout < 0) throw ParseFailure{"--timeout must not be negative"};
  if (v.attempts < 1) throw ParseFailure{"--attempts must be at least 1"};
  s.timeout = std::chrono::seconds(v.timeout);
  s.server_args = v.server_args;
  s.player_args = v.player_args;
  s.keep_text_logs = v.keep_text_logs;
  s.gzip_game_logs = !v.no_gzip;
  s.write_replay_page = v.html;
  s.attempts = v.attempts;
  s.profile = confFileOrFail(profilePath, v.profile, s.working_dir);
  s.era = confFileOrFail(eraPath, v.era, s.working_dir);
  return s;
}

// Two games at a time: the evaluations beside the learning games made a table1 1.2 times shorter on
// two cores (2026-12-17, the same results); one core gains nothing from it.
int defaultTable1Jobs() { return std::thread::hardware_concurrency() >= 2 ? 2 : 1; }

po::variables_map parseOptions(const std::vector<std::string>& args, const po::options_description& d,
                               const po::positional_options_description* positional) {
  po::variables_map vm;
  po::command_line_parser parser(args);
  parser.options(d);
  if (positional) parser.positional(*positional);
  po::store(parser.run(), vm);
  po::notify(vm);
  return vm;
}

bool asksForHelp(const std::vector<std::string>& args) {
  return std::find(args.begin(), args.end(), "--help") != args.end();
}

std::string helpOf(const std::string& command, const po::options_description& d) {
  std::ostringstream text;
  text << usageOf(command) << "\n\n" << d;
  return text.str();
}

}  // namespace pg::experiment::cli
