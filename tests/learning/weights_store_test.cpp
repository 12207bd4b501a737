// Weights files: exact round trip, clear errors for malformed files, and never a torn file.
#include "learning/weights_store.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "learning/reward_baseline.h"
#include "temp_dir.h"

namespace pg::learning {
namespace {

using testing::TempDir;

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string errorOf(const std::string& text) {
  try {
    parseWeights(text, "mf.weights");
  } catch (const WeightsFileError& e) {
    return e.what();
  }
  return "";
}

const WeightsRecord kOld{8, {0.25, -1.5, 3.125, 0.0, 7.0}, 3, 400, {-0.05, -1.0 / 3.0, -0.0125}};
const WeightsRecord kNew{8, {1.0, 2.0, 3.0, 4.0, 5.0}, 4, 520, {}};

TEST(WeightsStore, FormatAndParseRoundTripExactly) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> w(-1e3, 1e3);
  for (int i = 0; i < 100; ++i) {
    WeightsRecord r{6 + i % 4, {w(rng), w(rng), w(rng), 1e-300 * w(rng), w(rng)}, i, 1000L * i, {}};
    for (int k = 0; k < i % 51; ++k) r.recent_rewards.push_back(-1.0 / (1.0 + std::abs(w(rng))));
    EXPECT_EQ(parseWeights(formatWeights(r), "x"), r);
  }
  EXPECT_TRUE(formatWeights(kOld).starts_with("passgrad-weights 1\n"));
}

// The running_mean baseline's window (reward_baseline.h) travels in the file: empty, partly filled and
// full windows read back exactly and in order.
TEST(WeightsStore, TheRecentRewardsWindowSurvivesASaveAndLoad) {
  TempDir dir;
  const auto path = weightsPath(dir.path(), 8);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> length(6, 300);
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{17}, kRewardWindowSize}) {
    WeightsRecord r = kNew;
    for (std::size_t i = 0; i < n; ++i) r.recent_rewards.push_back(-1.0 / length(rng));
    saveWeights(path, r);
    EXPECT_EQ(loadWeights(path, 8), r) << n;
    EXPECT_NE(readAll(path).find("\nrecent_rewards"), std::string::npos);
  }
}

// Files written before the baseline existed have no recent_rewards line: they load, with an empty
// window, and keep loading when saved again in the new format.
TEST(WeightsStore, AFileWithoutRecentRewardsLoadsWithAnEmptyWindow) {
  const std::string old_format =
      "passgrad-weights 1\n# w1..w5\nunum 8\nweights 0.5 -0.25 0 1e-05 2\ngames_learned 5\nepisodes_learned 9\nend\n";
  const WeightsRecord r = parseWeights(old_format, "old.weights");
  EXPECT_EQ(r, (WeightsRecord{8, {0.5, -0.25, 0, 1e-05, 2}, 5, 9, {}}));
  EXPECT_TRUE(r.recent_rewards.empty());
  EXPECT_EQ(parseWeights(formatWeights(r), "new"), r);
}

TEST(WeightsStore, SavedFileLoadsAndAMissingFileIsNotAnError) {
  TempDir dir;
  const auto path = weightsPath(dir.path() / "sub", 8);
  EXPECT_EQ(path.filename(), "midfielder_8.weights");
  EXPECT_FALSE(loadWeights(path, 8).has_value());
  saveWeights(path, kOld);
  EXPECT_EQ(loadWeights(path, 8), kOld);
  saveWeights(path, kNew);
  EXPECT_EQ(loadWeights(path, 8), kNew);
  EXPECT_THROW(loadWeights(path, 7), WeightsFileError);  // another midfielder's file
  // No temp file is left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path() / "sub")) ++files;
  EXPECT_EQ(files, 1);
}

TEST(WeightsStore, MalformedFilesGiveErrorsNamingTheLine) {
  const std::string good = formatWeights(kOld);
  EXPECT_EQ(errorOf(good), "");
  EXPECT_NE(errorOf("").find("no header"), std::string::npos);
  EXPECT_NE(errorOf("weights 1 2 3 4 5\n").find("mf.weights:1:"), std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 2\n").find("version"), std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 1\nunum 8\nweights 1 2 3 4\n").find("mf.weights:3: expected 5 weights"),
            std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 1\nunum 8\nweights 1 2 x 4 5\n").find("weight 3"), std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 1\nunum 8\nweights 1 2 nan 4 5\n").find("weight 3"), std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 1\nunum 8\nunum 8\n").find("mf.weights:3: duplicate"), std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 1\nspeed 8\n").find("unknown key 'speed'"), std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 1\nunum 8\nweights 1 2 3 4 5\ngames_learned 1\n").find("episodes_learned"),
            std::string::npos);
  EXPECT_NE(errorOf("passgrad-weights 1\nunum 8\nweights 1 2 3 4 5\ngames_learned -1\nepisodes_learned 0\n")
                .find("games_learned"),
            std::string::npos);
  const std::string head = "passgrad-weights 1\nunum 8\nweights 1 2 3 4 5\ngames_learned 1\nepisodes_learned 0\n";
  std::string too_many = head + "recent_rewards";
  for (std::size_t i = 0; i <= kRewardWindowSize; ++i) too_many += " -0.1";
  EXPECT_NE(errorOf(too_many + "\nend\n").find("mf.weights:6: at most 50 recent rewards, got 51"), std::string::npos)
      << errorOf(too_many + "\nend\n");
  EXPECT_NE(errorOf(head + "recent_rewards -0.1 x\nend\n").find("mf.weights:6: recent reward 2"), std::string::npos);
  EXPECT_NE(errorOf(head + "recent_rewards inf\nend\n").find("recent reward 1"), std::string::npos);
  EXPECT_NE(errorOf(head + "recent_rewards -0.1\nrecent_rewards -0.2\nend\n").find("mf.weights:7: duplicate"),
            std::string::npos);
  EXPECT_EQ(errorOf(head + "recent_rewards\nend\n"), "");
  // A file cut anywhere (short of the final newline) is never taken for a valid one.
  for (std::size_t cut = 0; cut + 1 < good.size(); ++cut)
    EXPECT_THROW(parseWeights(good.substr(0, cut), "cut"), WeightsFileError) << cut;
  EXPECT_NE(errorOf(good + "unum 9\n").find("after 'end'"), std::string::npos);
  TempDir dir;
  writeText(dir / "bad.weights", "passgrad-weights 1\nunum eight\n");
  try {
    loadWeights(dir / "bad.weights", 8);
    ADD_FAILURE() << "no error";
  } catch (const WeightsFileError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.weights:2:"), std::string::npos) << e.what();
  }
}

TEST(WeightsStore, AnInterruptedWriteLeavesTheOldFileValid) {
  TempDir dir;
  const auto path = dir / "midfielder_8.weights";
  saveWeights(path, kOld);
  for (WriteStage stage : {WriteStage::TempPartlyWritten, WriteStage::TempSynced}) {
    EXPECT_THROW(saveWeights(path, kNew,
                             [stage](WriteStage s) {
                               if (s == stage) throw std::runtime_error("interrupted");
                             }),
                 std::runtime_error);
    EXPECT_EQ(loadWeights(path, 8), kOld);
  }
}

TEST(WeightsStore, AProcessKilledMidWriteLeavesTheOldFileValid) {
  TempDir dir;
  const auto path = dir / "midfielder_8.weights";
  saveWeights(path, kOld);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child dies half-way through writing the temp file, without any clean-up.
    saveWeights(path, kNew, [](WriteStage s) {
      if (s == WriteStage::TempPartlyWritten) ::_exit(3);
    });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(loadWeights(path, 8), kOld);
  // The torn temp file is there, and is torn; the next save still succeeds.
  auto torn = path;
  torn += ".tmp." + std::to_string(child);
  ASSERT_TRUE(std::filesystem::exists(torn));
  EXPECT_THROW(parseWeights(readAll(torn), "torn"), WeightsFileError);
  saveWeights(path, kNew);
  EXPECT_EQ(loadWeights(path, 8), kNew);
}

TEST(WeightsStore, UnwritableDirectoryIsAClearError) {
  TempDir dir;
  writeText(dir / "file", "x");
  EXPECT_THROW(saveWeights(dir / "file" / "midfielder_8.weights", kOld), WeightsFileError);
}

}  // namespace
}  // namespace pg::learning
