// A seeded series plays the same games as the build that wrote tests/data/series_digests.txt: the
// same (show ...) records in every game log and the same decision logs, episode logs and weights.
// Changes that only make the runner, the server or the logs faster must keep it passing; a change
// meant to alter play writes the file again:
//   PASSGRAD_SERIES_DIGESTS_OUT=tests/data/series_digests.txt build/tests/experiment_test --gtest_filter='SeriesRepeat.*'
// (PASSGRAD_E2E_BIN_DIR=OTHER/build/bin plays the series with another build's experiment, server and
// player.) The file was first written by a4d07ed, whose only base team is today's profile passgrad,
// and the profiles, the viewer's logs and the faster runner still reproduced it (ad50dc0); it was
// written again when each team got one seed (players draw from seed + 7919 * unum), which changes the
// random streams on purpose, and when the weights' digests began to leave out comment lines (the
// weights file's comment changed; the rest of each file still gave the old digests). It was written
// again when a player began to say "k" only for a kick that took place, the cycle after its kick
// counter rose (before: with every kick command, refused ones too): the show records' say counters
// changed; these games' decision logs, episodes and weights kept their digests. It was written again
// when the experiments began to play in the paper's server era by default (--era rcssserver-13:
// backward dashes, 4 dash directions, more stamina, drop balls after 200 cycles, the older catch):
// every game changed. `--era rcssserver-19` plays the server's own defaults, as before. When the era
// began to give our server 13.2.2's catch (--catch-rules 13: no catch ban after a miss, no punch) the
// file stayed as it was: the series' short games have no catch that misses (a full game does change).
// It was written again when our server began to execute one think phase's player commands in a
// seeded shuffled order each cycle (--command-order shuffled, the new default) instead of left 1-11
// then right 1-11: every game changed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/util/files.h"
#include <unistd.h>

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

// FNV-1a, 64 bits: enough to tell two files apart, and the same on every machine.
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// A game log's text, plain or gzipped (zlib reads both).
std::string readGameLog(const fs::path& path) {
  std::string text;
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) return text;
  char buffer[1 << 16];
  for (int n; (n = gzread(file, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  gzclose(file);
  return text;
}

std::string showRecords(const std::string& log) {
  std::istringstream in(log);
  std::string shows;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("(show ", 0) == 0) shows += line + "\n";
  return shows;
}

// A weights file without its recent_rewards line (the running-mean baseline's window came later, and
// no rule of play reads it unless reward_baseline = running_mean) and without its comment lines
// (what they say has changed; nothing reads them).
std::string weightsWithoutUnreadLines(const std::string& text) {
  std::istringstream in(text);
  std::string kept;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("recent_rewards", 0) != 0 && line.rfind('#', 0) != 0) kept += line + "\n";
  return kept;
}

// "NAME DIGEST" lines: per game the show records, per learner file its content.
std::map<std::string, std::string> digests(const fs::path& out) {
  std::map<std::string, std::string> d;
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(out)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& path : files) {
    const std::string name = fs::relative(path, out).string();
    const std::string file = path.filename().string();
    if (file.find(".rcg") != std::string::npos && file.rfind("incomplete", 0) != 0) {
      const std::string shows = showRecords(readGameLog(path));
      d[fs::relative(path.parent_path(), out).string() + "/shows"] =
          hex(fnv1a(shows)) + " " + std::to_string(std::count(shows.begin(), shows.end(), '\n'));
    } else if (path.extension() == ".csv" &&
               (path.parent_path().filename() == "decisions" ||
                (path.parent_path().filename() == "episodes" && path.parent_path().parent_path().filename() != "decisions"))) {
      // A game's decisions/options/ and decisions/episodes/ (for its replay page) came later and are
      // made from the same decisions and episodes.
      d[name] = hex(fnv1a(readTextFile(path)));
    } else if (path.extension() == ".weights" && path.parent_path().filename() == "weights") {
      d[name] = hex(fnv1a(weightsWithoutUnreadLines(readTextFile(path))));
    }
  }
  return d;
}

int run(const std::string& command) {
  const int status = std::system((command + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SeriesRepeat, ASeededSeriesPlaysTheGamesOfTheDigestFile) {
  const char* override_dir = std::getenv("PASSGRAD_E2E_BIN_DIR");
  const fs::path bin = override_dir ? fs::path(override_dir) : fs::path(PASSGRAD_BIN_DIR);
  for (const char* program : {"experiment", "soccer_server", "player"})
    if (!fs::exists(bin / program)) GTEST_SKIP() << (bin / program).string() << " is not built";
  // Kept when the test fails, for a look at the games.
  const fs::path out = fs::temp_directory_path() / ("series-repeat-" + std::to_string(::getpid()));
  fs::remove_all(out);
  struct Folder {
    fs::path p;
    const fs::path& path() const { return p; }
  } dir{out};
  const std::string experiment = (bin / "experiment").string();
  // Two evaluation games (both sides) and one learning game, 600 cycles each, with the base team the
  // previous main had (profile passgrad: it must still play exactly as it did).
  ASSERT_EQ(run(experiment + " evaluate --profile passgrad --weights none --games 2 --half-time 30 --seed 7 --out " +
                (dir.path() / "eval").string()), 0);
  ASSERT_EQ(run(experiment + " learn --profile passgrad --games 1 --half-time 30 --seed 7 --out " +
                (dir.path() / "learn").string()), 0);
  // And one game of the default base team (uva2003: the original's rules, UvA's intercept and
  // interception point, the paper's server era), so that a change of the default's play shows too.
  ASSERT_EQ(run(experiment + " evaluate --profile uva2003 --weights none --games 1 --half-time 30 --seed 7 --out " +
                (dir.path() / "eval-uva2003").string()), 0);

  std::string text;
  for (const auto& [name, digest] : digests(dir.path())) text += name + ' ' + digest + '\n';
  if (const char* digest_file = std::getenv("PASSGRAD_SERIES_DIGESTS_OUT")) {
    writeFileAtomically(digest_file, text);
    fs::remove_all(out);
    GTEST_SKIP() << "wrote " << digest_file;
  }
  const std::string expected = readTextFile(fs::path(PASSGRAD_TEST_DATA_DIR) / "series_digests.txt");
  ASSERT_FALSE(expected.empty()) << "tests/data/series_digests.txt is missing";
  // Three game logs and the learners' files: not an empty comparison.
  EXPECT_GE(std::count(expected.begin(), expected.end(), '\n'), 3 + 4 + 4);
  // A synch server steps without a player that has not answered within 1250 ms: on a machine loaded
  // that much the game may differ without any fault in the code; say so when it happened.
  std::string missed;
  for (const auto& entry : fs::recursive_directory_iterator(out))
    if (entry.path().filename() == "server.log" && readTextFile(entry.path()).find("missed a cycle") != std::string::npos)
      missed += " " + entry.path().string();
  EXPECT_EQ(text, expected) << "the series played differently (game logs' show records or learner files), see "
                            << out << (missed.empty() ? "; no cycle was missed" : "; cycles were missed in" + missed);
  if (!HasFailure()) fs::remove_all(out);
}

}  // namespace
}  // namespace pg::experiment
