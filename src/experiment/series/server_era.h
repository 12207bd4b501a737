#pragma once
// The server era of a series: a conf file of conf/server/ whose parameters every game's server gets
// before the --server-arg values (so those still win). rcssserver-13 holds the defaults of the
// paper's time (rcssserver 13.2.2) where they differ from rcssserver 19's; rcssserver-19 holds none,
// so the server plays with its own defaults (soccer_server's are rcssserver 19's). The parameters are
// passed as `server::NAME=VALUE` arguments, which our server and a real rcssserver both take.
#include <filesystem>
#include <string>
#include <vector>

namespace pg::experiment {

// The paper's manuscript was received on 2009-09-07, before rcssserver 14.0.0 (2009-11-01): its games
// ran on rcssserver 13.2.2 or older. Chosen by that date, not by any result.
inline constexpr const char* kDefaultEra = "rcssserver-13";

// A name stands for ROOT/conf/server/NAME.conf; a value with a '/' or ending in .conf is a file
// (relative to the current folder). Throws std::runtime_error for an empty value.
std::filesystem::path eraPath(const std::string& name_or_file, const std::filesystem::path& root);

// What an era file gives a game's server.
struct EraArguments {
  // Its `server::NAME = VALUE` / `player::NAME = VALUE` lines as `server::NAME=VALUE` arguments, in
  // file order: parameters, which our server and a real rcssserver both take.
  std::vector<std::string> parameters;
  // Its `soccer_server::NAME = VALUE` lines as options of our server (`soccer_server::catch_rules = 13`
  // is `--catch-rules 13`): rules of the era that are no parameter of rcssserver, so only our server
  // gets them (a real rcssserver plays its own rule there).
  std::vector<std::string> own_server_options;
};

// Reads an era file; `#` starts a comment. Throws std::runtime_error naming the file (and line) when it
// cannot be read, a line has another form, the name is not a parameter (or an option) of the server,
// or the value does not fit it.
EraArguments eraArguments(const std::filesystem::path& era);

// "era NAME fnv1a64:HEX" for the settings files of a series (resuming under another era is refused).
std::string eraSettingsLine(const std::filesystem::path& era);

}  // namespace pg::experiment
