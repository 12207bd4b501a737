#include "experiment/series/profile_file.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;

fs::path profilePath(const std::string& name_or_file, const fs::path& root) {
  if (name_or_file.empty()) throw std::runtime_error("--profile must not be empty");
  const bool is_file = name_or_file.find('/') != std::string::npos || fs::path(name_or_file).extension() == ".conf";
  if (is_file) return fs::absolute(name_or_file).lexically_normal();
  return root / "conf" / "profiles" / (name_or_file + ".conf");
}

void requireProfile(const fs::path& profile) {
  std::error_code error;
  if (fs::is_regular_file(profile, error)) return;
  const fs::path folder = profile.parent_path();
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (entry.path().extension() == ".conf") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown profile: no file " + profile.string() + " (profiles in " + folder.string() +
                           ": " + (known.empty() ? "none" : known) + ")");
}

std::string profileFingerprint(const fs::path& profile) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : readTextFile(profile)) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return profile.string() + " fnv1a64:" + hex;
}

bool validRewardBaseline(const std::string& value) { return value == "none" || value == "running_mean"; }

}  // namespace pg::experiment
