// Fig. 2 / Fig. 3 data from episode logs, and the PNGs when gnuplot is there.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "experiment/report/figures.h"
#include "experiment/util/files.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace {

void writeLog(const std::filesystem::path& file, int episodes, double reward) {
  std::ofstream out(file);
  out << "episode,begin,end,L,r,decisions,w1,w2,w3,w4,w5\n";
  for (int e = 1; e <= episodes; ++e) out << e << ",0,10,10," << reward << ",1," << e << ",0,0,0," << 2 * e << "\n";
}

TEST(Figures, DataFilesFollowTheEpisodeLogs) {
  const TempDir dir;
  const auto episodes = dir.path() / "episodes";
  std::filesystem::create_directories(episodes);
  writeLog(episodes / "mf_8.csv", 60, -0.1);
  writeLog(episodes / "mf_6.csv", 10, -0.5);
  const auto result = drawLearningFigures(episodes, dir.path() / "figures", dir.path() / "fig2.png",
                                          dir.path() / "fig3.png");
  // mf_8: 60 episodes -> r50 from episode 50 to 60; mf_6: 10 episodes -> running mean of all 10.
  std::istringstream r50(readTextFile(dir.path() / "figures" / "r50_mf_8.dat"));
  std::string comment;
  std::getline(r50, comment);
  long count = 0;
  double value = 0.0;
  int lines = 0;
  while (r50 >> count >> value) {
    ++lines;
    EXPECT_NEAR(value, -0.1, 1e-12);
  }
  EXPECT_EQ(lines, 11);
  EXPECT_EQ(count, 60);
  const std::string weights = readTextFile(dir.path() / "figures" / "weights_mf_8.dat");
  EXPECT_NE(weights.find("\n60 60 0 0 0 120\n"), std::string::npos) << weights.substr(0, 200);
  if (gnuplotPngTerminal().empty()) GTEST_SKIP() << "no gnuplot with a png terminal here";
  ASSERT_EQ(result.written.size(), 2u);
  EXPECT_EQ(readTextFile(dir.path() / "fig2.png").substr(1, 3), "PNG");
  EXPECT_EQ(readTextFile(dir.path() / "fig3.png").substr(1, 3), "PNG");
}

TEST(Figures, NoLogsIsANoteNotACrash) {
  const TempDir dir;
  const auto result = drawLearningFigures(dir.path() / "none", dir.path() / "figures", dir.path() / "fig2.png",
                                          dir.path() / "fig3.png");
  EXPECT_TRUE(result.written.empty());
  ASSERT_EQ(result.notes.size(), 1u);
}

}  // namespace
}  // namespace pg::experiment
