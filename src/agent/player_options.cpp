#include "agent/player_options.h"

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pg {
namespace po = boost::program_options;
namespace {

constexpr const char* kUsage =
    "usage: player --host H --port P --team NAME [--goalie] [--conf FILE] [--seed S] [--log-dir DIR]\n"
    "              [--log-level off|error|info|debug|trace] [--reconnect UNUM]\n"
    "              [--policy learn|greedy|random] [--weights DIR] [--temperature T] [--learning-rate EPS]\n"
    "              [--episode-log FILE] [--decision-log FILE]";

// Options that may appear on the command line and in the conf file.
po::options_description describe(PlayerOptions& o) {
  po::options_description d("player options");
  d.add_options()
      ("help", "print this help")
      ("host", po::value(&o.host), "server host")
      ("port", po::value(&o.port), "server player port")
      ("team", po::value(&o.team), "team name (1-15 characters)")
      ("goalie", po::bool_switch(&o.goalie), "connect as the goalkeeper")
      ("conf", po::value(&o.conf), "player conf file")
      ("seed", po::value<std::uint64_t>(), "random seed")
      ("log-dir", po::value(&o.log_dir), "folder of the per-player debug log")
      ("log-level", po::value(&o.log_level), "off, error, info, debug or trace")
      ("reconnect", po::value(&o.reconnect_unum), "take over uniform number UNUM of the team")
      ("policy", po::value<std::string>(), "learn, greedy or random")
      ("weights", po::value<std::string>(), "folder of the midfielders' weight files")
      ("temperature", po::value<std::string>(), "Boltzmann temperature T while learning")
      ("learning-rate", po::value<std::string>(), "learning rate epsilon")
      ("episode-log", po::value<std::string>(), "episode CSV ({unum} is replaced), or none")
      ("decision-log", po::value<std::string>(), "midfielder's decision CSV ({unum} is replaced), or none")
      ("formations", po::value(&o.formations), "formations file")
      ("learning-conf", po::value(&o.learning_conf), "learning conf file")
      ("server-timeout", po::value(&o.server_timeout_s), "seconds of silence before exiting")
      ("see-wait-ms", po::value(&o.see_wait_ms), "real-time: ms to wait for a due see")
      ("init-timeout", po::value(&o.init_timeout_s), "seconds to wait for the init reply")
      ("init-attempts", po::value(&o.init_attempts), "how many times to send init")
      ("stamina-reserve", po::value(&o.stamina_reserve), "stamina kept when positioning")
      ("set-play-urgency", po::value(&o.set_play_urgency_cycles), "cycles before a second taker goes")
      ("version", po::value(&o.version), "protocol version");
  return d;
}

OptionsError fail(const std::string& message) { return OptionsError{message, kUsage}; }

// `path` itself when it exists or is absolute, else the same relative path under `root` if that exists.
std::string resolve(const std::string& path, const std::string& root) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (root.empty() || fs::path(path).is_absolute() || fs::exists(path, ec)) return path;
  const fs::path candidate = fs::path(root) / path;
  return fs::exists(candidate, ec) ? candidate.string() : path;
}

std::optional<std::string> validate(const PlayerOptions& o) {
  if (o.team.empty() || o.team.size() > 15) return "--team must have 1-15 characters";
  for (char c : o.team)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '+'))
      return "--team may contain letters, digits, '-', '_' and '+' only";
  if (o.port <= 0 || o.port > 65535) return "--port must be 1..65535";
  if (o.reconnect_unum < 0 || o.reconnect_unum > 11) return "--reconnect must be a uniform number 1..11";
  if (o.server_timeout_s <= 0.0) return "--server-timeout must be positive";
  if (o.see_wait_ms < 0.0 || o.see_wait_ms > 90.0) return "--see-wait-ms must be in [0, 90]";
  if (o.init_attempts < 1) return "--init-attempts must be at least 1";
  static const char* levels[] = {"off", "error", "info", "debug", "trace"};
  bool level_ok = false;
  for (const char* l : levels) level_ok = level_ok || o.log_level == l;
  if (!level_ok) return "--log-level must be off, error, info, debug or trace";
  return std::nullopt;
}

}  // namespace

OptionsResult parsePlayerOptions(const std::vector<std::string>& args, const std::string& project_root) {
  PlayerOptions o;
  po::options_description d = describe(o);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(d).run(), vm);
    if (vm.count("help")) {
      std::ostringstream text;
      text << kUsage << "\n\n" << d;
      return HelpRequested{text.str()};
    }
    // The conf file named on the command line (or the default) fills what the command line left open.
    const bool conf_explicit = vm.count("conf") > 0;
    const std::string conf = resolve(conf_explicit ? vm["conf"].as<std::string>() : o.conf, project_root);
    if (std::ifstream in(conf); in) {
      po::store(po::parse_config_file(in, d, false), vm);
    } else if (conf_explicit) {
      return fail("cannot open conf file '" + conf + "'");
    }
    po::notify(vm);
  } catch (const po::error& e) {
    return fail(e.what());
  }
  if (vm.count("seed")) o.seed = vm["seed"].as<std::uint64_t>();
  o.formations = resolve(o.formations, project_root);
  o.learning_conf = resolve(o.learning_conf, project_root);

  try {
    if (std::filesystem::exists(o.learning_conf)) o.learning = learning::loadLearningConf(o.learning_conf);
    const std::pair<const char*, const char*> learning_names[] = {
        {"policy", "policy"}, {"weights", "weights_dir"}, {"temperature", "temperature"},
        {"learning-rate", "learning_rate"}, {"episode-log", "episode_log"},
        {"decision-log", "decision_log"}};
    for (const auto& [option, name] : learning_names)
      if (vm.count(option)) learning::applyLearningOption(o.learning, name, vm[option].as<std::string>());
  } catch (const learning::LearningOptionsError& e) {
    return fail(e.what());
  }
  if (auto err = validate(o)) return fail(*err);
  return o;
}

OptionsResult parsePlayerOptions(int argc, const char* const* argv, const std::string& project_root) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parsePlayerOptions(args, project_root);
}

}  // namespace pg
