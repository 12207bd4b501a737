// How a --profile value names a profile (common/params/profile_names.h), for player and runner alike.
#include "common/params/profile_names.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace pg {
namespace {
namespace fs = std::filesystem;

TEST(ProfileNames, AValueWithASlashOrEndingInConfIsAFileAnyOtherAName) {
  EXPECT_FALSE(namesProfileFile("uva2003"));
  EXPECT_FALSE(namesProfileFile("passgrad"));
  EXPECT_FALSE(namesProfileFile("my.profile"));
  EXPECT_TRUE(namesProfileFile("mine.conf"));
  EXPECT_TRUE(namesProfileFile("runs/x/profile"));
  EXPECT_TRUE(namesProfileFile("/abs/uva2003.conf"));
  EXPECT_EQ(profileRelativePath("uva2003"), fs::path("conf/profiles/uva2003.conf"));
}

TEST(ProfileNames, TheProfilesOfAFolderAreItsConfFilesSorted) {
  const fs::path folder = fs::temp_directory_path() / ("profile-names-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  EXPECT_EQ(profilesIn(folder), "none");
  for (const char* file : {"uva2003.conf", "notes.txt", "passgrad.conf", "a.conf.bak"}) std::ofstream(folder / file) << "x\n";
  EXPECT_EQ(profilesIn(folder), "passgrad, uva2003");
  EXPECT_EQ(profilesIn(folder / "missing"), "none");
  fs::remove_all(folder);
}

}  // namespace
}  // namespace pg
