#include "common/params/profile_names.h"

#include <algorithm>
#include <vector>

namespace pg {

bool namesProfileFile(std::string_view value) {
  return value.find('/') != std::string_view::npos || std::filesystem::path(value).extension() == ".conf";
}

std::filesystem::path profileRelativePath(const std::string& name) {
  return std::filesystem::path("conf") / "profiles" / (name + ".conf");
}

std::string profilesIn(const std::filesystem::path& folder) {
  std::error_code error;
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error))
    if (entry.path().extension() == ".conf") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string known;
  for (const auto& name : names) known += (known.empty() ? "" : ", ") + name;
  return known.empty() ? "none" : known;
}

}  // namespace pg
