#include "server/log/log_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "inflated.h"

namespace pg::server {
namespace {

using test::inflated;

// About 1.5 MB of log-like lines: several times the writers' 256 KB buffers.
std::string logLikeText() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-52.5, 52.5);
  std::string text;
  for (int t = 1; text.size() < 1'500'000; ++t) {
    text += "(show " + std::to_string(t);
    for (int p = 0; p < 22; ++p) text += " ((l " + std::to_string(p) + ") " + std::to_string(coordinate(rng)) + ")";
    text += ")\n";
  }
  return text;
}

class LogOutputTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("pg_log_output_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_P(LogOutputTest, WritesTheTextEveryReaderGetsBack) {
  const std::string text = logLikeText();
  const std::string path = (dir_ / "game.rcg").string();
  LogOutput out;
  ASSERT_FALSE(out.open(path, GetParam()));
  EXPECT_TRUE(out.isOpen());
  // Pieces of every size, and single characters, in the order a writer sends them.
  std::size_t at = 0;
  for (std::size_t piece = 1; at < text.size(); piece = piece * 3 % 100'003 + 1) {
    const std::size_t n = std::min(piece, text.size() - at);
    if (n == 1) out.put(text[at]);
    else out.write(std::string_view(text).substr(at, n));
    at += n;
  }
  EXPECT_TRUE(out.close());
  EXPECT_FALSE(out.isOpen());
  EXPECT_TRUE(inflated(path) == text);  // zlib reads plain files as they are
  if (GetParam() > 0) EXPECT_LT(std::filesystem::file_size(path), text.size() / 2);
  else EXPECT_EQ(std::filesystem::file_size(path), text.size());
}

TEST_P(LogOutputTest, AnEmptyLogIsAValidFile) {
  const std::string path = (dir_ / "empty.rcg").string();
  LogOutput out;
  ASSERT_FALSE(out.open(path, GetParam()));
  EXPECT_TRUE(out.close());
  EXPECT_EQ(inflated(path), "");
  if (GetParam() > 0) {
    std::ifstream raw(path, std::ios::binary);
    EXPECT_EQ(raw.get(), 0x1f);  // gzip's magic number
    EXPECT_EQ(raw.get(), 0x8b);
  }
}

TEST_P(LogOutputTest, AFolderThatIsNotThereIsAReason) {
  LogOutput out;
  const auto reason = out.open((dir_ / "missing" / "game.rcg").string(), GetParam());
  ASSERT_TRUE(reason);
  EXPECT_NE(reason->find("No such file"), std::string::npos) << *reason;
  EXPECT_FALSE(out.isOpen());
}

// A full disk loses the log, and close says so instead of leaving a truncated file unnoticed.
TEST_P(LogOutputTest, AFullDiskIsAFailedClose) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  LogOutput out;
  ASSERT_FALSE(out.open("/dev/full", GetParam()));
  out.write(logLikeText());
  EXPECT_FALSE(out.close());
}

INSTANTIATE_TEST_SUITE_P(Levels, LogOutputTest, ::testing::Values(0, 1, 2, 9),
                         [](const ::testing::TestParamInfo<int>& level) { return "level" + std::to_string(level.param); });

}  // namespace
}  // namespace pg::server
