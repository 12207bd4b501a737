#include "server/app/options.h"

#include <charconv>

#include "common/params/param_io.h"

namespace pg::server {
namespace {

std::optional<std::uint64_t> parseSeed(std::string_view text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace

std::string serverUsage() {
  return "usage: soccer_server [server::NAME=VALUE ...] [player::NAME=VALUE ...] [--conf FILE] [--seed N]\n"
         "                     [--host ADDR] [--help]\n"
         "  server::NAME=VALUE  set a server parameter (e.g. server::synch_mode=true server::half_time=10)\n"
         "  player::NAME=VALUE  set a heterogeneous player parameter (e.g. player::random_seed=42)\n"
         "  --conf FILE         read NAME = VALUE lines (server:: / player:: prefixes allowed) before the\n"
         "                      command-line assignments are applied\n"
         "  --seed N            seed of every random draw (same seed + same clients = same game)\n"
         "  --host ADDR         address to bind (default 127.0.0.1)\n"
         "  --pregame-pause-ms MS  synch mode: minimum think phase before kick-off while players are\n"
         "                      missing (default 50, as rcssserver)\n"
         "  --catch-rules 19|13 the goalkeeper catch of rcssserver 19 (default) or of 13.2.2 (a catch\n"
         "                      that misses the area sets no catch ban; conf/server/rcssserver-13.conf sets it\n"
         "                      as soccer_server::catch_rules = 13)\n"
         "  --command-order shuffled|sides  synch mode: the order in which one think phase's player\n"
         "                      commands are executed; shuffled (default) = a fresh order each cycle drawn\n"
         "                      from the seed and the cycle, sides = left 1-11 then right 1-11 (soccer_server::command_order)\n";
}

namespace {

// A fixed team name must be one a player could init with (15 of [-+_a-zA-Z0-9]), and the two must
// differ. rcssserver silently drops a name with other characters, cuts a longer one and ignores the
// second of two equal ones; we refuse to start instead, so that a tournament set-up cannot show the
// real names by mistake.
std::optional<std::string> checkFixedTeamName(const std::string& name, const char* param) {
  const bool bad_char = name.find_first_not_of("+-_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789") !=
                        std::string::npos;
  if (bad_char || name.size() > 15)
    return std::string("server::") + param + "='" + name + "': a team name is at most 15 of the characters [-+_a-zA-Z0-9]";
  return std::nullopt;
}

std::optional<std::string> checkFixedTeamNames(const ServerParam& sp) {
  if (auto e = checkFixedTeamName(sp.fixed_teamname_l, "fixed_teamname_l")) return e;
  if (auto e = checkFixedTeamName(sp.fixed_teamname_r, "fixed_teamname_r")) return e;
  if (!sp.fixed_teamname_l.empty() && sp.fixed_teamname_l == sp.fixed_teamname_r)
    return "server::fixed_teamname_l and server::fixed_teamname_r are both '" + sp.fixed_teamname_l + "'";
  return std::nullopt;
}

// `soccer_server::NAME = VALUE` lines of a conf file: our server's own options there (an era's rule that
// is no parameter of rcssserver, conf/server/rcssserver-13.conf), read as the command line's.
std::optional<std::string> applyOwnOption(ServerOptions& o, std::string_view group, std::string_view name,
                                          std::string_view value) {
  if (group != "soccer_server")
    return "unknown parameter group '" + std::string(group) + "' (expected server::, player:: or soccer_server::)";
  if (name == "command_order") {
    const auto order = parseCommandOrder(value);
    if (!order) return "soccer_server::command_order needs shuffled or sides";
    o.command_order = *order;
    return std::nullopt;
  }
  if (name != "catch_rules")
    return "unknown option soccer_server::" + std::string(name) + " (known: catch_rules, command_order)";
  if (value != "19" && value != "13") return "soccer_server::catch_rules needs 19 or 13";
  o.catch_rules = value == "13" ? CatchRules::Rcssserver13 : CatchRules::Rcssserver19;
  return std::nullopt;
}

}  // namespace

OptionsResult parseServerOptions(const std::vector<std::string>& args) {
  ServerOptions o;
  ParamDiagnostics diags;
  std::vector<std::string> assignments;
  std::vector<std::string> confs;
  std::optional<CatchRules> command_line_catch;
  std::optional<CommandOrder> command_line_order;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](const char* what) -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      (void)what;
      return args[++i];
    };
    if (a == "--help" || a == "-help" || a == "-h") {
      o.help = true;
    } else if (a == "--conf" || a == "-conf" || a == "--include" || a == "-include") {
      const auto v = value("FILE");
      if (!v) return {std::nullopt, a + " needs a file name"};
      confs.push_back(*v);
    } else if (a == "--seed") {
      const auto v = value("N");
      const auto seed = v ? parseSeed(*v) : std::nullopt;
      if (!seed) return {std::nullopt, "--seed needs a non-negative integer"};
      o.seed = seed;
    } else if (a == "--pregame-pause-ms") {
      const auto v = value("MS");
      const auto ms = v ? parseSeed(*v) : std::nullopt;
      if (!ms || *ms > 10000) return {std::nullopt, "--pregame-pause-ms needs an integer 0..10000"};
      o.pregame_pause_ms = static_cast<int>(*ms);
    } else if (a == "--catch-rules") {
      const auto v = value("19|13");
      if (!v || (*v != "19" && *v != "13")) return {std::nullopt, "--catch-rules needs 19 or 13"};
      command_line_catch = *v == "13" ? CatchRules::Rcssserver13 : CatchRules::Rcssserver19;
    } else if (a == "--command-order") {
      const auto v = value("shuffled|sides");
      const auto order = v ? parseCommandOrder(*v) : std::nullopt;
      if (!order) return {std::nullopt, "--command-order needs shuffled or sides"};
      command_line_order = order;
    } else if (a == "--host") {
      const auto v = value("ADDR");
      if (!v || v->empty()) return {std::nullopt, "--host needs an address"};
      o.host = *v;
    } else if ((a.starts_with("server::") || a.starts_with("player::")) && a.find('=') == std::string::npos) {
      return {std::nullopt, "'" + a + "' needs a value: " + a + "=VALUE"};
    } else if (isParamArgument(a)) {
      assignments.push_back(a);
    } else {
      return {std::nullopt, "unknown argument '" + a + "'"};
    }
  }
  const auto own_option = [&o](std::string_view group, std::string_view name, std::string_view value) {
    return applyOwnOption(o, group, name, value);
  };
  for (const std::string& conf : confs)
    if (auto err = loadParamFile(o.sp, o.pp, conf, "server", diags, own_option)) return {std::nullopt, *err};
  // As with parameters, the command line wins over a conf file.
  if (command_line_catch) o.catch_rules = *command_line_catch;
  if (command_line_order) o.command_order = *command_line_order;
  for (const std::string& a : assignments)
    if (auto err = applyParamArgument(o.sp, o.pp, a, diags)) return {std::nullopt, *err};
  // rcssserver's server::random_seed is not a v19 protocol parameter; accept it as the seed.
  if (const auto it = o.sp.unknown.find("random_seed"); it != o.sp.unknown.end()) {
    const auto seed = parseSeed(it->second);
    if (!seed) return {std::nullopt, "server::random_seed needs a non-negative integer"};
    if (!o.seed) o.seed = seed;
    o.sp.unknown.erase(it);
  }
  for (const auto& [name, v] : o.sp.unknown) o.warnings.push_back("unknown parameter server::" + name + " (ignored)");
  for (const auto& [name, v] : o.pp.unknown) o.warnings.push_back("unknown parameter player::" + name + " (ignored)");
  if (o.sp.simulator_step <= 0) return {std::nullopt, "server::simulator_step must be positive"};
  if (auto err = checkFixedTeamNames(o.sp)) return {std::nullopt, *err};
  return {std::move(o), {}};
}

}  // namespace pg::server
