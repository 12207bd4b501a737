#pragma once
// The variants of an ablation of a base-team profile: the profile itself, the profile with one of its
// setting groups set to the other profile's values, the other profile whole, the profile in UvA's
// other formation (uva-433 <-> uva-442, when it plays one of them), and the profile with the
// learners' running-mean reward baseline. Profiles are player conf files (name = value), handled here
// as text: a variant is the profile's text with some values replaced, so its comments stay readable.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pg::experiment {

// The settings of a profile file, in file order, from "name = value" lines ('#' comments).
std::vector<std::pair<std::string, std::string>> readProfileSettings(const std::string& text);

// `text` with the value of each named setting replaced (a comment saying so is added above it).
// Throws std::runtime_error when a name is not set in `text`.
std::string withSettings(const std::string& text, const std::map<std::string, std::string>& values,
                         const std::string& why);

// The profile settings that belong together: one UvA rule each (see conf/profiles/uva2003.conf).
struct SettingGroup {
  std::string name;                // e.g. "goalie_catch"
  std::vector<std::string> keys;   // e.g. {"goalie-catches-teammates-ball"}
  // Used when both profiles agree on every key (so that the group is still tested): the other value.
  std::map<std::string, std::string> alternative;
};
const std::vector<SettingGroup>& profileSettingGroups();

struct AblationVariant {
  std::string id;           // folder name under variants/, e.g. "1-uva2003", "3-flip-goalie_catch"
  std::string description;  // for the table
  std::string profile_text; // the profile file the variant plays with
  std::string reward_baseline;  // empty: the player's default (none)
  // The variant whose N = 0 games are the same games (same profile text and seeds): reused.
  std::optional<std::string> same_n0_as;
};

// `base` and `other` are the two profiles' texts and names.
std::vector<AblationVariant> ablationVariants(const std::string& base_name, const std::string& base_text,
                                              const std::string& other_name, const std::string& other_text);

}  // namespace pg::experiment
