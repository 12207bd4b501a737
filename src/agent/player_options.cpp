#include "agent/player_options.h"

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/params/profile_names.h"

namespace pg {
namespace po = boost::program_options;
namespace {

constexpr const char* kUsage =
    "usage: player --host H --port P --team NAME [--goalie] [--conf FILE] [--seed S] [--log-dir DIR]\n"
    "              [--log-level off|error|info|debug|trace] [--reconnect UNUM]\n"
    "              [--policy learn|greedy|random] [--weights DIR] [--temperature T] [--learning-rate EPS]\n"
    "              [--episode-log FILE] [--decision-log FILE] [--reward-baseline none|running_mean]\n"
    "              [--reward inverse_length|remaining_length|territory|goal]\n"
    "              [--profile uva2003|uva2003-demeer5|passgrad|FILE] [base-team settings: see conf/profiles]\n"
    "              [--formations uva-433|uva-442|passgrad|FILE]";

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
      ("version", po::value(&o.version), "protocol version")
      ("reward-baseline", po::value<std::string>(), "REINFORCE baseline: none or running_mean")
      ("reward", po::value<std::string>(),
       "reward rule: inverse_length (the paper's -1/L), remaining_length, territory or goal")
      ("profile", po::value(&o.profile), "base-team profile: a name in conf/profiles, a file, or none")
      ("ball-known-confidence", po::value(&o.base.ball_known_confidence),
       "the ball's position is acted on from this confidence on (0..1), else it is searched")
      ("known-player-confidence", po::value(&o.base.known_player_confidence),
       "players count as known from this confidence on (0..1; 0: any remembered player)")
      ("pass-candidates", po::value<std::string>(), "pass receivers: teammates (goalie included) or field_players")
      ("goalie-catches-teammates-ball", po::value(&o.base.goalie_catches_teammates_ball),
       "the goalie catches a ball a teammate played last (yes/no)")
      ("possession-shift", po::value(&o.base.possession_shift), "metres the ball counts further forward while ours")
      ("max-x-to-ball-when-ours", po::value(&o.base.max_x_to_ball_when_ours),
       "players behind the ball may go up to it while ours (yes/no)")
      ("pass-end-speed", po::value(&o.base.pass_end_speed), "ball speed at the receiver")
      ("lead-passes", po::value(&o.base.lead_passes), "play passes ahead of a moving receiver (yes/no)")
      ("ghost-removal", po::value<std::string>(), "missing players in view: fade or cone_edge")
      ("strategy", po::value<std::string>(), "base-team rules: demeer5 (UvA's deMeer5) or passgrad")
      ("strategic-position", po::value<std::string>(), "strategic positions: uva or passgrad")
      ("kick-skill", po::value<std::string>(), "kicks: uva (UvA's one-cycle kickTo) or planner")
      ("look", po::value<std::string>(), "head and view: uva (head on the ball, normal view) or passgrad")
      ("stamina", po::value<std::string>(), "stamina reserves: uva (none) or passgrad")
      ("pass-learners", po::value<std::string>(), "the formation's learners pass (formation) or nobody (none)")
      ("intercept", po::value<std::string>(), "going for the ball: uva (UvA's intercept) or passgrad");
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

// A profile name is looked up as conf/profiles/NAME.conf; a value with a '/' or ending in .conf is a file.
std::variant<std::string, OptionsError> profileFile(const std::string& profile, const std::string& root) {
  namespace fs = std::filesystem;
  const bool is_file = namesProfileFile(profile);
  const std::string path = resolve(is_file ? profile : profileRelativePath(profile).string(), root);
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return path;
  if (is_file) return fail("cannot open profile file '" + path + "'");
  fs::path folder = fs::path(path).parent_path();
  if (!fs::is_directory(folder, ec) && !root.empty()) folder = (fs::path(root) / profileRelativePath(profile)).parent_path();
  return fail("unknown profile '" + profile + "' (no " + path + "; profiles: " + profilesIn(folder) + ")");
}

// The profile's own settings, checked to be complete: a profile is a full description of a base team.
std::variant<po::parsed_options, OptionsError> readProfile(const std::string& path, const po::options_description& d) {
  std::ifstream in(path);
  if (!in) return fail("cannot open profile file '" + path + "'");
  try {
    po::parsed_options parsed = po::parse_config_file(in, d, false);
    std::set<std::string> given;
    for (const auto& option : parsed.options) given.insert(option.string_key);
    if (given.count("profile")) return fail("profile " + path + ": a profile cannot name another profile");
    for (const auto& name : profileSettingNames())
      if (!given.count(name)) return fail("profile " + path + " does not set '" + name + "'");
    return parsed;
  } catch (const po::error& e) {
    return fail("profile " + path + ": " + e.what());
  }
}

std::optional<std::string> stringOption(const po::variables_map& vm, const char* name) {
  if (!vm.count(name)) return std::nullopt;
  return vm[name].as<std::string>();
}

std::optional<std::string> applyBaseTeamChoices(const po::variables_map& vm, BaseTeamSettings& base) {
  if (const auto v = stringOption(vm, "pass-candidates")) {
    if (*v != "teammates" && *v != "field_players") return "pass-candidates must be teammates or field_players";
    base.pass_to_goalie = *v == "teammates";
  }
  if (const auto v = stringOption(vm, "ghost-removal")) {
    if (*v != "fade" && *v != "cone_edge") return "ghost-removal must be fade or cone_edge";
    base.ghost_removal = *v == "fade" ? GhostRemoval::Fade : GhostRemoval::ConeEdge;
  }
  const std::pair<const char*, std::pair<const char*, const char*>> choices[] = {
      {"strategy", {"demeer5", "passgrad"}},       {"strategic-position", {"uva", "passgrad"}},
      {"kick-skill", {"uva", "planner"}},          {"look", {"uva", "passgrad"}},
      {"stamina", {"uva", "passgrad"}},            {"pass-learners", {"formation", "none"}},
      {"intercept", {"uva", "passgrad"}}};
  bool* const flags[] = {&base.demeer5, &base.uva_strategic_position, &base.uva_kick,
                         &base.uva_look, &base.uva_stamina, &base.learners_pass, &base.uva_intercept};
  for (std::size_t i = 0; i < std::size(choices); ++i) {
    const auto& [name, values] = choices[i];
    if (const auto v = stringOption(vm, name)) {
      if (*v != values.first && *v != values.second)
        return std::string(name) + " must be " + values.first + " or " + values.second;
      *flags[i] = *v == values.first;
    }
  }
  if (!(base.ball_known_confidence > 0.0 && base.ball_known_confidence <= 1.0))
    return "ball-known-confidence must be in (0, 1]";
  if (!(base.known_player_confidence >= 0.0 && base.known_player_confidence <= 1.0))
    return "known-player-confidence must be in [0, 1]";
  if (!(base.possession_shift >= 0.0 && base.possession_shift <= 20.0)) return "possession-shift must be in [0, 20] m";
  if (!(base.pass_end_speed > 0.0 && base.pass_end_speed <= 3.0)) return "pass-end-speed must be in (0, 3]";
  return std::nullopt;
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

std::string formationsFileFor(const std::string& value) {
  // UvA's deMeer5 formation (FT_433_OFFENSIVE, learners 6-9) and its 4-4-2 FT_DEFENSIVE.
  if (value == "uva-433") return "conf/formations-uva2003-433.conf";
  if (value == "uva-442") return "conf/formations-uva2003.conf";
  if (value == "passgrad") return "conf/formations.conf";
  return value;
}

const std::vector<std::string>& profileSettingNames() {
  static const std::vector<std::string> names = {
      "known-player-confidence", "pass-candidates", "goalie-catches-teammates-ball", "formations",
      "possession-shift", "max-x-to-ball-when-ours", "pass-end-speed", "lead-passes", "ghost-removal",
      "strategy", "strategic-position", "kick-skill", "look", "stamina", "pass-learners", "ball-known-confidence",
      "intercept"};
  return names;
}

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
    // Then the profile (named on the command line, else in the conf file), then the conf file: each
    // fills only what the ones before it left open.
    const bool conf_explicit = vm.count("conf") > 0;
    const std::string conf = resolve(conf_explicit ? vm["conf"].as<std::string>() : o.conf, project_root);
    std::optional<po::parsed_options> conf_options;
    if (std::ifstream in(conf); in) {
      conf_options = po::parse_config_file(in, d, false);
    } else if (conf_explicit) {
      return fail("cannot open conf file '" + conf + "'");
    }
    std::string profile = vm.count("profile") ? vm["profile"].as<std::string>() : "";
    if (profile.empty() && conf_options)
      for (const auto& option : conf_options->options)
        if (option.string_key == "profile" && !option.value.empty()) profile = option.value.front();
    if (!profile.empty() && profile != "none") {
      const auto file = profileFile(profile, project_root);
      if (const auto* error = std::get_if<OptionsError>(&file)) return *error;
      auto parsed = readProfile(std::get<std::string>(file), d);
      if (const auto* error = std::get_if<OptionsError>(&parsed)) return *error;
      po::store(std::get<po::parsed_options>(parsed), vm);
    }
    if (conf_options) po::store(*conf_options, vm);
    po::notify(vm);
    if (profile == "none") o.profile.clear();
    if (auto err = applyBaseTeamChoices(vm, o.base)) return fail(*err);
  } catch (const po::error& e) {
    return fail(e.what());
  }
  if (vm.count("seed")) o.seed = vm["seed"].as<std::uint64_t>();
  o.formations = resolve(formationsFileFor(o.formations), project_root);
  o.learning_conf = resolve(o.learning_conf, project_root);

  try {
    if (std::filesystem::exists(o.learning_conf)) o.learning = learning::loadLearningConf(o.learning_conf);
    const std::pair<const char*, const char*> learning_names[] = {
        {"policy", "policy"}, {"weights", "weights_dir"}, {"temperature", "temperature"},
        {"learning-rate", "learning_rate"}, {"episode-log", "episode_log"},
        {"decision-log", "decision_log"}, {"reward-baseline", "reward_baseline"},
        {"reward", "reward"}};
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
