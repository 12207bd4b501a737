// experiment ablation: the variants made from the two profiles, and a whole (tiny) ablation with the
// stand-in server and player.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "experiment/ablation/ablation_run.h"
#include "experiment/ablation/ablation_variants.h"
#include "experiment/report/run_report.h"
#include "experiment/util/files.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

const fs::path kProfiles = fs::path(PASSGRAD_SOURCE_DIR) / "conf" / "profiles";

std::map<std::string, std::string> settingsMap(const std::string& text) {
  std::map<std::string, std::string> m;
  for (const auto& [k, v] : readProfileSettings(text)) m[k] = v;
  return m;
}

std::vector<AblationVariant> realVariants() {
  return ablationVariants("uva2003", readTextFile(kProfiles / "uva2003.conf"), "passgrad",
                          readTextFile(kProfiles / "passgrad.conf"));
}

TEST(AblationVariants, OneFlipPerSettingGroupPlusTheTwoProfilesUvasOtherFormationAndTheBaseline) {
  const auto variants = realVariants();
  ASSERT_EQ(variants.size(), 12u);
  EXPECT_EQ(variants.front().id, "1-uva2003");
  EXPECT_EQ(variants[1].id, "2-passgrad");
  EXPECT_EQ(variants[11].id, "12-uva2003-running_mean");
  EXPECT_EQ(variants[11].reward_baseline, "running_mean");
  EXPECT_EQ(variants[11].same_n0_as, std::optional<std::string>("1-uva2003"));
  EXPECT_EQ(variants[11].profile_text, variants[0].profile_text);
  EXPECT_EQ(variants[1].profile_text, readTextFile(kProfiles / "passgrad.conf"));

  const auto base = settingsMap(variants[0].profile_text);
  const auto other = settingsMap(variants[1].profile_text);
  std::set<std::string> ids;
  for (std::size_t k = 2; k <= 9; ++k) {
    const AblationVariant& v = variants[k];
    ids.insert(v.id);
    const auto flipped = settingsMap(v.profile_text);
    ASSERT_EQ(flipped.size(), base.size()) << v.id;
    const SettingGroup& group = profileSettingGroups()[k - 2];
    EXPECT_EQ(v.id, std::to_string(k + 1) + "-flip-" + group.name);
    for (const auto& [key, value] : flipped) {
      const bool in_group = std::find(group.keys.begin(), group.keys.end(), key) != group.keys.end();
      if (!in_group) {
        EXPECT_EQ(value, base.at(key)) << v.id << " changed " << key;
      } else if (base.at(key) != other.at(key)) {
        EXPECT_EQ(value, other.at(key)) << v.id << " " << key;
      } else {
        EXPECT_NE(value, base.at(key)) << v.id << " " << key;  // both agree: the other choice
      }
    }
  }
  EXPECT_EQ(ids.size(), 8u);
  // UvA's other formation: only `formations` changes, uva-442 <-> uva-433.
  const AblationVariant& swapped = variants[10];
  const auto swapped_settings = settingsMap(swapped.profile_text);
  const std::string other_formation = base.at("formations") == "uva-433" ? "uva-442" : "uva-433";
  EXPECT_EQ(swapped.id, "11-formation-" + other_formation);
  EXPECT_EQ(swapped_settings.at("formations"), other_formation);
  for (const auto& [key, value] : swapped_settings) {
    if (key == "formations") continue;
    EXPECT_EQ(value, base.at(key)) << key;
  }
  // Both profiles pass to the goalkeeper, so that group is tested with field players only.
  EXPECT_EQ(settingsMap(variants[3].profile_text).at("pass-candidates"), "field_players");
}

TEST(AblationVariants, ReplacingAMissingSettingIsAnError) {
  EXPECT_THROW(withSettings("a = 1\n", {{"b", "2"}}, "test"), std::runtime_error);
  const std::string edited = withSettings("# c\na = 1 # note\nb = 2\n", {{"a", "3"}}, "why");
  EXPECT_EQ(settingsMap(edited), (std::map<std::string, std::string>{{"a", "3"}, {"b", "2"}}));
  EXPECT_NE(edited.find("# ablation: why (was 1)"), std::string::npos);
}

TEST(Ablation, RunsEveryVariantResumesAndWritesItsTable) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  AblationConfig config;
  config.out = dir.path() / "ablation";
  config.profile_file = kProfiles / "uva2003.conf";
  config.other_file = kProfiles / "passgrad.conf";
  config.games_learn = 1;
  config.checkpoint = 1;
  config.games_eval = 2;
  config.jobs = 2;
  config.game.server = EXPERIMENT_FAKE_SERVER;
  config.game.player = EXPERIMENT_FAKE_PLAYER;
  config.game.working_dir = dir.path();
  config.game.half_time = 10.0;
  config.game.timeout = std::chrono::seconds(20);
  std::ostringstream log;
  const auto written = runAblation(config, ports, log);
  ASSERT_EQ(written.size(), 2u);
  const std::string md = readTextFile(config.out / "ablation.md");
  for (const AblationVariant& v : realVariants()) {
    EXPECT_NE(md.find("| " + v.id + " |"), std::string::npos) << v.id << "\n" << md;
    const fs::path folder = variantFolder(config.out, v.id);
    EXPECT_EQ(readTextFile(folder / "profile.conf"), v.profile_text);
    EXPECT_NE(readTextFile(folder / "learn_settings.txt").find(folder.string() + "/profile.conf"), std::string::npos);
    EXPECT_EQ(fs::exists(evaluationFolder(folder, 0) / "eval.csv"), !v.same_n0_as.has_value()) << v.id;
    EXPECT_TRUE(fs::exists(evaluationFolder(folder, 1) / "eval.csv")) << v.id;
  }
  EXPECT_NE(readTextFile(variantFolder(config.out, "12-uva2003-running_mean") / "learn_settings.txt")
                .find("reward_baseline running_mean"),
            std::string::npos);
  EXPECT_NE(log.str().find("ablation: variant 12 of 12"), std::string::npos) << log.str();
  // Every row has its N = 0 and N = 1 results (2 games each).
  const std::string csv = readTextFile(config.out / "ablation.csv");
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  int count = 0;
  while (std::getline(rows, line)) {
    ++count;
    EXPECT_NE(line.find("\",2,"), std::string::npos) << line;  // n0_games = 2
  }
  EXPECT_EQ(count, 12);
  // Run again: nothing left to play.
  std::ostringstream again;
  runAblation(config, ports, again);
  EXPECT_EQ(again.str().find("game "), std::string::npos) << again.str();
  // Other settings in the same folder are refused.
  config.games_eval = 3;
  EXPECT_THROW(runAblation(config, ports, again), std::runtime_error);
}

}  // namespace
}  // namespace pg::experiment
