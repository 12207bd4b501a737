#include "experiment/series/profile_file.h"

#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "common/params/profile_names.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;

fs::path profilePath(const std::string& name_or_file, const fs::path& root) {
  if (name_or_file.empty()) throw std::runtime_error("--profile must not be empty");
  if (namesProfileFile(name_or_file)) return fs::absolute(name_or_file).lexically_normal();
  return root / profileRelativePath(name_or_file);
}

void requireProfile(const fs::path& profile) {
  std::error_code error;
  if (fs::is_regular_file(profile, error)) return;
  const fs::path folder = profile.parent_path();
  throw std::runtime_error("unknown profile: no file " + profile.string() + " (profiles in " + folder.string() +
                           ": " + profilesIn(folder) + ")");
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
