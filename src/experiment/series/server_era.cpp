#include "experiment/series/server_era.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "common/params/param_io.h"
#include "common/params/profile_names.h"
#include "experiment/series/profile_file.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

std::string trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

// Names the eras beside an unknown one, as an unknown profile is named.
[[noreturn]] void failUnreadable(const fs::path& era) {
  throw std::runtime_error("unknown era: no file " + era.string() + " (eras in " + era.parent_path().string() + ": " +
                           profilesIn(era.parent_path()) + ")");
}

// The options of soccer_server an era may set: `soccer_server::NAME = VALUE` and the values it takes.
struct OwnServerOption {
  const char* name;
  const char* option;
  std::vector<std::string> values;
};
const std::vector<OwnServerOption>& ownServerOptions() {
  static const std::vector<OwnServerOption> options = {{"catch_rules", "--catch-rules", {"13", "19"}}};
  return options;
}

std::vector<std::string> ownServerOption(const std::string& name, const std::string& value, const std::string& where) {
  for (const auto& known : ownServerOptions()) {
    if (name != known.name) continue;
    if (std::find(known.values.begin(), known.values.end(), value) == known.values.end()) {
      std::string values;
      for (const auto& v : known.values) values += (values.empty() ? "" : " or ") + v;
      throw std::runtime_error(where + "soccer_server::" + name + " takes " + values + ", not '" + value + "'");
    }
    return {known.option, value};
  }
  throw std::runtime_error(where + "unknown option soccer_server::" + name + " (known: catch_rules)");
}

}  // namespace

fs::path eraPath(const std::string& name_or_file, const fs::path& root) {
  if (name_or_file.empty()) throw std::runtime_error("--era must not be empty");
  if (namesProfileFile(name_or_file)) return fs::absolute(name_or_file).lexically_normal();
  return root / "conf" / "server" / (name_or_file + ".conf");
}

EraArguments eraArguments(const fs::path& era) {
  std::ifstream in(era);
  if (!in) failUnreadable(era);
  EraArguments arguments;
  ServerParam sp;
  PlayerParam pp;
  ParamDiagnostics diags;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string where = era.string() + ":" + std::to_string(number) + ": ";
    const std::string text = trimmed(line.substr(0, line.find('#')));
    if (text.empty()) continue;
    const auto equals = text.find('=');
    const std::string name = equals == std::string::npos ? text : trimmed(text.substr(0, equals));
    const std::string value = equals == std::string::npos ? std::string() : trimmed(text.substr(equals + 1));
    if (equals != std::string::npos && name.starts_with("soccer_server::")) {
      const auto option = ownServerOption(name.substr(std::string("soccer_server::").size()), value, where);
      arguments.own_server_options.insert(arguments.own_server_options.end(), option.begin(), option.end());
      continue;
    }
    if (equals == std::string::npos || !(name.starts_with("server::") || name.starts_with("player::")))
      throw std::runtime_error(where + "expected 'server::NAME = VALUE', 'player::NAME = VALUE' or 'soccer_server::NAME = VALUE'");
    const std::string argument = name + "=" + value;
    if (auto error = applyParamArgument(sp, pp, argument, diags)) throw std::runtime_error(where + *error);
    // A misspelt name would silently leave the server's default: refuse it.
    if (!sp.unknown.empty() || !pp.unknown.empty()) throw std::runtime_error(where + "unknown parameter " + name);
    arguments.parameters.push_back(argument);
  }
  return arguments;
}

std::string eraSettingsLine(const fs::path& era) {
  // The content's hash, not the path: the same era read from another checkout is the same era.
  const std::string fingerprint = profileFingerprint(era);
  return "era " + era.stem().string() + " " + fingerprint.substr(fingerprint.rfind(' ') + 1) + "\n";
}

}  // namespace pg::experiment
