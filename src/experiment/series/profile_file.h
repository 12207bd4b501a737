#pragma once
// The base-team profile both teams of a series play with (conf/profiles/NAME.conf or a file; the
// player reads it, see conf/profiles/uva2003.conf). The runner only finds the file and notes what it
// held, so that resuming a series with an edited or other profile is refused.
#include <filesystem>
#include <string>

namespace pg::experiment {

inline constexpr const char* kDefaultProfile = "uva2003";

// A name stands for ROOT/conf/profiles/NAME.conf; a value with a '/' or ending in .conf is a file
// (relative to the current folder). Throws std::runtime_error for an empty value only.
std::filesystem::path profilePath(const std::string& name_or_file, const std::filesystem::path& root);

// Throws std::runtime_error, naming the profiles beside it, when `profile` is not a readable file.
void requireProfile(const std::filesystem::path& profile);

// "PATH fnv1a64:HEX" of the file's content, for the settings files of a series.
std::string profileFingerprint(const std::filesystem::path& profile);

// The REINFORCE baseline values the player takes (--reward-baseline).
bool validRewardBaseline(const std::string& value);

}  // namespace pg::experiment
