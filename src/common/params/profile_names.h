#pragma once
// How a --profile value names a base-team profile, the same for the player and the experiment runner:
// a value with a '/' or ending in .conf is a file; any other value is a NAME, the project's file
// conf/profiles/NAME.conf.
#include <filesystem>
#include <string>
#include <string_view>

namespace pg {

bool namesProfileFile(std::string_view value);

// conf/profiles/NAME.conf, relative to the project folder.
std::filesystem::path profileRelativePath(const std::string& name);

// The profiles in `folder` (its .conf files without the extension), sorted and joined with ", ";
// "none" when it has none or cannot be read. For the error that names an unknown profile.
std::string profilesIn(const std::filesystem::path& folder);

}  // namespace pg
