#include "experiment/ablation/ablation_variants.h"

#include <sstream>
#include <stdexcept>

namespace pg::experiment {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// name and value of a "name = value" line, or nothing for blank and comment lines.
std::optional<std::pair<std::string, std::string>> settingOf(const std::string& line) {
  std::string body = line.substr(0, line.find('#'));
  const auto eq = body.find('=');
  if (trim(body).empty() || eq == std::string::npos) return std::nullopt;
  return std::make_pair(trim(body.substr(0, eq)), trim(body.substr(eq + 1)));
}

std::string valueIn(const std::vector<std::pair<std::string, std::string>>& settings, const std::string& key) {
  for (const auto& [k, v] : settings)
    if (k == key) return v;
  throw std::runtime_error("the profile does not set '" + key + "'");
}

}  // namespace

std::vector<std::pair<std::string, std::string>> readProfileSettings(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> settings;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (auto s = settingOf(line)) settings.push_back(*s);
  return settings;
}

std::string withSettings(const std::string& text, const std::map<std::string, std::string>& values,
                         const std::string& why) {
  std::ostringstream out;
  std::istringstream in(text);
  std::map<std::string, bool> done;
  for (std::string line; std::getline(in, line);) {
    const auto s = settingOf(line);
    if (s && values.count(s->first)) {
      out << "# ablation: " << why << " (was " << s->second << ")\n" << s->first << " = " << values.at(s->first) << "\n";
      done[s->first] = true;
    } else {
      out << line << "\n";
    }
  }
  for (const auto& [key, value] : values)
    if (!done.count(key)) throw std::runtime_error("the profile does not set '" + key + "'");
  return out.str();
}

const std::vector<SettingGroup>& profileSettingGroups() {
  static const std::vector<SettingGroup> groups = {
      {"known_players", {"known-player-confidence"}, {}},
      {"pass_candidates", {"pass-candidates"}, {{"pass-candidates", "field_players"}}},
      {"goalie_catch", {"goalie-catches-teammates-ball"}, {}},
      {"formation", {"formations"}, {}},
      {"possession_shift", {"possession-shift", "max-x-to-ball-when-ours"}, {}},
      {"pass_kick", {"pass-end-speed", "lead-passes"}, {}},
      {"ghost_removal", {"ghost-removal"}, {}},
      // UvA's own decision rules, strategic positions, kick, look, stamina and intercept (uva2003-demeer5.conf).
      {"base_rules", {"strategy", "strategic-position", "kick-skill", "look", "stamina", "intercept"}, {}},
  };
  return groups;
}

std::vector<AblationVariant> ablationVariants(const std::string& base_name, const std::string& base_text,
                                              const std::string& other_name, const std::string& other_text) {
  const auto base = readProfileSettings(base_text);
  const auto other = readProfileSettings(other_text);
  std::vector<AblationVariant> variants;
  const auto add = [&](std::string name, std::string description, std::string text, std::string baseline = {},
                       std::optional<std::string> same_n0 = std::nullopt) {
    const std::string id = std::to_string(variants.size() + 1) + "-" + name;
    variants.push_back({id, std::move(description), std::move(text), std::move(baseline), std::move(same_n0)});
  };
  // The two whole profiles first: a partly finished ablation already compares them.
  add(base_name, base_name + " as it is", base_text);
  add(other_name, other_name + " as it is", other_text);
  for (const SettingGroup& group : profileSettingGroups()) {
    std::map<std::string, std::string> values;
    bool differs = false;
    for (const auto& key : group.keys) {
      values[key] = valueIn(other, key);
      differs = differs || values[key] != valueIn(base, key);
    }
    std::string source = other_name + "'s value";
    if (!differs) {
      if (group.alternative.empty()) continue;  // nothing to flip
      values = group.alternative;
      source = "the other choice (both profiles agree)";
    }
    std::string change;
    for (const auto& [key, value] : values) change += (change.empty() ? "" : ", ") + key + " = " + value;
    add("flip-" + group.name, base_name + " with " + change + " (" + source + ")",
        withSettings(base_text, values, group.name + " set to " + source));
  }
  // UvA's two formations with four learners: FT_433_OFFENSIVE (learners 6-9, 9 a striker) against
  // FT_DEFENSIVE (4-4-2), whichever the profile does not play.
  const std::string formation = valueIn(base, "formations");
  if (formation == "uva-433" || formation == "uva-442") {
    const std::string swapped = formation == "uva-433" ? "uva-442" : "uva-433";
    add("formation-" + swapped, base_name + " with formations = " + swapped + " (UvA's other formation)",
        withSettings(base_text, {{"formations", swapped}}, "formation set to UvA's other one"));
  }
  add(base_name + "-running_mean", base_name + " with reward_baseline = running_mean", base_text, "running_mean",
      variants.front().id);
  return variants;
}

}  // namespace pg::experiment
