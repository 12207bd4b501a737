#include "common/params/param_io.h"

#include <fstream>

namespace pg {
namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

ParamError applyGroupValue(ServerParam& sp, PlayerParam& pp, std::string_view group, std::string_view name,
                           std::string_view value, ParamDiagnostics& diags) {
  if (group == "server") return applyParam(sp, serverParamTable(), "server", name, value, diags);
  if (group == "player") return applyParam(pp, playerParamTable(), "player", name, value, diags);
  return "unknown parameter group '" + std::string(group) + "' (expected server:: or player::)";
}

template <class Owner>
std::string serialize(const Owner& owner, const ParamTable<Owner>& table, std::string_view head, int version) {
  std::string out = "(";
  out += head;
  out += ' ';
  for (const auto& f : table.fields()) {
    if (f.since_version > version) continue;
    out += '(';
    out += f.name;
    out += ' ';
    out += formatParam(owner, f);
    out += ')';
  }
  out += ')';
  return out;
}

}  // namespace

ParamError readServerParam(ServerParam& sp, sexp::Node message, ParamDiagnostics& diags) {
  if (message.head() != "server_param") return std::string("expected (server_param ...)");
  return applyParamMessage(sp, serverParamTable(), "server", message, diags);
}

ParamError readPlayerParam(PlayerParam& pp, sexp::Node message, ParamDiagnostics& diags) {
  if (message.head() != "player_param") return std::string("expected (player_param ...)");
  return applyParamMessage(pp, playerParamTable(), "player", message, diags);
}

ParamError readPlayerType(PlayerType& type, sexp::Node message, ParamDiagnostics& diags) {
  if (message.head() != "player_type") return std::string("expected (player_type ...)");
  const sexp::Node id_entry = message.child(1);
  if (!id_entry.isList() || id_entry.head() != "id" || !id_entry.child(1).toInt())
    return std::string("player_type: missing (id N)");
  type.id = static_cast<int>(*id_entry.child(1).toInt());
  return applyParamMessage(type, playerTypeTable(), "player_type", message, diags, "id");
}

bool isParamArgument(std::string_view argument) {
  return (argument.starts_with("server::") || argument.starts_with("player::")) &&
         argument.find('=') != std::string_view::npos;
}

ParamError applyParamArgument(ServerParam& sp, PlayerParam& pp, std::string_view argument, ParamDiagnostics& diags) {
  const auto sep = argument.find("::");
  const auto eq = argument.find('=');
  if (sep == std::string_view::npos || eq == std::string_view::npos || eq < sep)
    return "'" + std::string(argument) + "' is not of the form server::name=value or player::name=value";
  const std::string_view group = argument.substr(0, sep);
  const std::string_view name = trim(argument.substr(sep + 2, eq - sep - 2));
  const std::string_view value = trim(argument.substr(eq + 1));
  if (name.empty()) return "'" + std::string(argument) + "': empty parameter name";
  return applyGroupValue(sp, pp, group, name, value, diags);
}

ParamError loadParamFile(ServerParam& sp, PlayerParam& pp, const std::string& path, std::string_view default_group,
                         ParamDiagnostics& diags, const OtherGroupHandler& other_group) {
  std::ifstream in(path);
  if (!in) return "cannot open parameter file '" + path + "'";
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view text = line;
    if (const auto hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
    text = trim(text);
    if (text.empty()) continue;
    const auto eq = text.find('=');
    if (eq == std::string_view::npos)
      return path + ":" + std::to_string(number) + ": expected 'name = value', got '" + std::string(text) + "'";
    std::string_view key = trim(text.substr(0, eq));
    std::string_view group = default_group;
    if (const auto sep = key.find("::"); sep != std::string_view::npos) {
      group = key.substr(0, sep);
      key = key.substr(sep + 2);
    }
    const std::string_view value = trim(text.substr(eq + 1));
    const bool param_group = group == "server" || group == "player";
    if (auto err = param_group || !other_group ? applyGroupValue(sp, pp, group, key, value, diags)
                                               : other_group(group, key, value))
      return path + ":" + std::to_string(number) + ": " + *err;
  }
  return std::nullopt;
}

std::string serializeServerParam(const ServerParam& sp, int version) {
  return serialize(sp, serverParamTable(), "server_param", version);
}

std::string serializePlayerParam(const PlayerParam& pp, int version) {
  return serialize(pp, playerParamTable(), "player_param", version);
}

std::string serializePlayerType(const PlayerType& type, int version) {
  std::string out = "(player_type (id " + std::to_string(type.id) + ")";
  for (const auto& f : playerTypeTable().fields()) {
    if (f.since_version > version) continue;
    out += '(';
    out += f.name;
    out += ' ';
    out += formatParam(type, f);
    out += ')';
  }
  out += ')';
  return out;
}

}  // namespace pg
