// --html: the replay page beside a series game's log, and table1.md's links to the first
// evaluation game of each N.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "experiment/cli/command_line.h"
#include "experiment/report/replay_links.h"
#include "experiment/series/replay_page.h"
#include "experiment/series/series_settings.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace {
namespace fs = std::filesystem;

const fs::path kProjectRoot = fs::path(PASSGRAD_TEST_DATA_DIR).parent_path().parent_path();

TEST(ReplayPage, HtmlIsAnOptionOfTheSeriesCommands) {
  const InstallPaths install{"/opt/pg/build/bin", "/opt/pg"};
  const auto with = parseCommandLine({"evaluate", "--weights", "none", "--out", "/tmp/e", "--html"}, install);
  ASSERT_TRUE(std::get_if<EvaluateCommand>(&with));
  EXPECT_TRUE(std::get<EvaluateCommand>(with).game.write_replay_page);
  const auto without = parseCommandLine({"table1", "--out", "/tmp/r"}, install);
  ASSERT_TRUE(std::get_if<Table1Command>(&without));
  EXPECT_FALSE(std::get<Table1Command>(without).game.write_replay_page);
}

TEST(ReplayPage, TidyingAGameFolderWritesTheGamesPageWithItsDecisions) {
  TempDir dir;
  const fs::path fixture = kProjectRoot / "tests" / "data" / "viewer" / "pg-eval-right";
  fs::copy(fixture, dir.path() / "eval_002", fs::copy_options::recursive);
  GameSettings settings;
  settings.working_dir = kProjectRoot;
  settings.write_replay_page = true;
  tidyGameFolder(settings, dir.path() / "eval_002");
  const fs::path page = dir.path() / "eval_002" / kReplayPageName;
  ASSERT_TRUE(fs::exists(page));
  std::ifstream in(page);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(text.str().find("\"mf_"), std::string::npos) << "the decision logs are in the page";
  EXPECT_FALSE(fs::exists(dir.path() / "eval_002" / "view.log"));

  fs::create_directories(dir.path() / "broken");
  std::ofstream(dir.path() / "broken" / "game.rcg") << "not a game log\n";
  EXPECT_FALSE(writeReplayPage(settings, dir.path() / "broken"));
  EXPECT_FALSE(fs::exists(dir.path() / "broken" / kReplayPageName));
  EXPECT_TRUE(fs::exists(dir.path() / "broken" / "game.rcg")) << "a failure loses nothing";
  EXPECT_TRUE(fs::exists(dir.path() / "broken" / "view.log")) << "and says why";
}

TEST(ReplayLinks, Table1LinksTheFirstEvaluationGameOfEachNThatHasAPage) {
  TempDir run;
  EXPECT_EQ(replayLinksMarkdown(run.path(), {0, 5}), "");
  for (const int n : {0, 10}) {
    fs::create_directories(run.path() / "eval" / std::to_string(n) / "games" / "eval_001");
    std::ofstream(run.path() / "eval" / std::to_string(n) / "games" / "eval_001" / kReplayPageName) << "<html>";
  }
  const std::string md = replayLinksMarkdown(run.path(), {0, 5, 10});
  EXPECT_NE(md.find("[N = 0](eval/0/games/eval_001/game.html) · [N = 10](eval/10/games/eval_001/game.html)"),
            std::string::npos) << md;
  EXPECT_EQ(md.find("N = 5"), std::string::npos);
}

}  // namespace
}  // namespace pg::experiment
