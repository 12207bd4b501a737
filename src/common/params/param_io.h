#pragma once
// Reading and writing parameter sets in every form they come in:
//   `(server_param (name value)...)`, `(player_param ...)`, `(player_type (id N)(name value)...)`,
//   command-line arguments `server::name=value` / `player::name=value`, and conf files of such lines.
// Every function reports a malformed value as an error that names the parameter; unknown names are kept
// in the struct's `unknown` map and reported once through ParamDiagnostics.
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "common/params/param_table.h"
#include "common/params/player_param.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "common/sexp/sexp_reader.h"

namespace pg {

using ParamError = std::optional<std::string>;  // nullopt = success

// Applies one (name value) pair, by table lookup.
template <class Owner>
ParamError applyParam(Owner& owner, const ParamTable<Owner>& table, std::string_view group, std::string_view name,
                      std::string_view value, ParamDiagnostics& diags) {
  if (const auto* field = table.find(name)) return setParam(owner, *field, value);
  owner.unknown.insert_or_assign(std::string(name), std::string(value));
  diags.warnUnknown(group, name);
  return std::nullopt;
}

// Applies every (name value) child of a message node such as `(server_param ...)`. The head atom is
// skipped; `skip` names children handled by the caller (e.g. "id" of player_type).
template <class Owner>
ParamError applyParamMessage(Owner& owner, const ParamTable<Owner>& table, std::string_view group, sexp::Node message,
                             ParamDiagnostics& diags, std::string_view skip = {}) {
  if (!message.isList()) return std::string(group) + ": not a list";
  for (sexp::Node entry = message.first().next(); entry.valid(); entry = entry.next()) {
    if (!entry.isList() || entry.size() != 2 || !entry.first().isAtom())
      return std::string(group) + ": malformed entry at byte " + std::to_string(entry.position());
    const std::string_view name = entry.first().text();
    if (!skip.empty() && name == skip) continue;
    const sexp::Node value = entry.child(1);
    if (value.isList()) return std::string(group) + ": parameter '" + std::string(name) + "' has a list value";
    // Strings come back without quotes from the reader; string members take them as they are.
    if (auto err = applyParam(owner, table, group, name, value.text(), diags)) return err;
  }
  return std::nullopt;
}

ParamError readServerParam(ServerParam& sp, sexp::Node message, ParamDiagnostics& diags);
ParamError readPlayerParam(PlayerParam& pp, sexp::Node message, ParamDiagnostics& diags);
// Reads `(player_type (id N)...)`. Fields not in the message keep the values `type` had.
ParamError readPlayerType(PlayerType& type, sexp::Node message, ParamDiagnostics& diags);

// One `server::name=value` or `player::name=value` argument. Returns an error for a bad form or value.
ParamError applyParamArgument(ServerParam& sp, PlayerParam& pp, std::string_view argument, ParamDiagnostics& diags);
// True when the argument looks like a parameter assignment (so a command line can route it).
bool isParamArgument(std::string_view argument);

// A conf file: one `server::name = value` / `player::name = value` per line (or `name = value`, taken
// to be in `default_group`), `#` starts a comment. Errors name the file and line. A line of another
// group (`GROUP::name = value`) goes to `other_group` when one is given (a program's own settings in
// the same file, e.g. soccer_server's `soccer_server::catch_rules`), and is an error otherwise.
using OtherGroupHandler = std::function<ParamError(std::string_view group, std::string_view name, std::string_view value)>;
ParamError loadParamFile(ServerParam& sp, PlayerParam& pp, const std::string& path, std::string_view default_group,
                         ParamDiagnostics& diags, const OtherGroupHandler& other_group = {});

// Serialisation as the server sends it: `(server_param (name value)...)` with the entries a client of
// `version` receives, and `(player_type (id N)(name value)...)` in the fixed field order.
std::string serializeServerParam(const ServerParam& sp, int version);
std::string serializePlayerParam(const PlayerParam& pp, int version);
std::string serializePlayerType(const PlayerType& type, int version);

}  // namespace pg
