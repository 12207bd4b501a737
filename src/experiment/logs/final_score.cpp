#include "experiment/logs/final_score.h"

#include <zlib.h>

#include <charconv>
#include <string>
#include <vector>

namespace pg::experiment {
namespace {

std::vector<std::string_view> splitWords(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ' && text[j] != '\t' && text[j] != '\r') ++j;
    if (j > i) words.push_back(text.substr(i, j - i));
    i = j;
  }
  return words;
}

bool toInt(std::string_view text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= 0;
}

// Cycle of a "(show TIME ..." line; -1 when the line is not one.
int showCycle(std::string_view line) {
  constexpr std::string_view prefix = "(show ";
  if (line.substr(0, prefix.size()) != prefix) return -1;
  line.remove_prefix(prefix.size());
  int cycle = 0;
  const auto [end, error] = std::from_chars(line.data(), line.data() + line.size(), cycle);
  return error == std::errc() && end != line.data() ? cycle : -1;
}

// The lines of a game log, plain or gzipped, read in large blocks (a full game's log is 20 MB).
class GameLogLines {
 public:
  explicit GameLogLines(const std::filesystem::path& path) : file_(gzopen(path.c_str(), "rb")) {
    if (file_) gzbuffer(file_, 1 << 17);
  }
  ~GameLogLines() {
    if (file_) gzclose(file_);
  }
  GameLogLines(const GameLogLines&) = delete;
  GameLogLines& operator=(const GameLogLines&) = delete;

  // The next line without its '\n'; valid until the next call. False at the end (or on an error).
  bool next(std::string_view& line) {
    for (;;) {
      const auto newline = data_.find('\n', begin_);
      if (newline != std::string::npos) {
        line = std::string_view(data_).substr(begin_, newline - begin_);
        begin_ = newline + 1;
        return true;
      }
      if (!file_ || at_end_) {
        if (begin_ >= data_.size()) return false;
        line = std::string_view(data_).substr(begin_);  // a last line without '\n'
        begin_ = data_.size();
        return true;
      }
      data_.erase(0, begin_);
      begin_ = 0;
      const std::size_t old_size = data_.size();
      data_.resize(old_size + kBlock);
      const int n = gzread(file_, data_.data() + old_size, kBlock);
      data_.resize(old_size + static_cast<std::size_t>(n > 0 ? n : 0));
      at_end_ = n <= 0;
    }
  }

 private:
  static constexpr unsigned kBlock = 1 << 18;
  gzFile file_;
  std::string data_;
  std::size_t begin_ = 0;
  bool at_end_ = false;
};

}  // namespace

std::optional<FinalScore> parseTeamRecord(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
  if (line.substr(0, 6) != "(team " || line.back() != ')') return std::nullopt;
  const auto words = splitWords(line.substr(6, line.size() - 7));
  if (words.size() < 5) return std::nullopt;
  FinalScore score;
  score.left_team = std::string(words[1]);
  score.right_team = std::string(words[2]);
  if (!toInt(words[0], score.cycle) || !toInt(words[3], score.left_score) || !toInt(words[4], score.right_score))
    return std::nullopt;
  return score;
}

std::optional<FinalScore> readFinalScoreFromRcg(const std::filesystem::path& rcg) {
  // zlib reads a plain file as it is, so one reader serves .rcg and .rcg.gz.
  GameLogLines lines(rcg);
  std::string_view line;
  if (!lines.next(line) || line.substr(0, 3) != "ULG") return std::nullopt;
  std::optional<FinalScore> last;
  int last_show = -1;
  while (lines.next(line)) {
    if (line.substr(0, 6) == "(team ") {
      if (auto score = parseTeamRecord(line)) last = std::move(score);
    } else if (const int cycle = showCycle(line); cycle >= 0) {
      last_show = cycle;
    }
  }
  if (last && last_show > last->cycle) last->cycle = last_show;
  return last;
}

std::optional<FinalScore> findFinalLine(std::string_view output) {
  constexpr std::string_view prefix = "FINAL ";
  std::optional<FinalScore> last;
  std::size_t start = 0;
  while (start < output.size()) {
    std::size_t end = output.find('\n', start);
    if (end == std::string_view::npos) end = output.size();
    std::string_view line = output.substr(start, end - start);
    start = end + 1;
    if (line.substr(0, prefix.size()) != prefix) continue;
    line.remove_prefix(prefix.size());
    const std::size_t space = line.find(' ');
    int show_cycle = 0;
    if (space == std::string_view::npos) continue;
    const auto [at, error] = std::from_chars(line.data(), line.data() + space, show_cycle);
    if (error != std::errc() || at != line.data() + space) continue;
    auto score = parseTeamRecord(line.substr(space + 1));
    if (!score) continue;
    if (show_cycle > score->cycle) score->cycle = show_cycle;
    last = std::move(score);
  }
  return last;
}

std::optional<FinalScore> findResultLine(std::string_view output) {
  std::optional<FinalScore> last;
  std::size_t start = 0;
  while (start < output.size()) {
    std::size_t end = output.find('\n', start);
    if (end == std::string_view::npos) end = output.size();
    const auto words = splitWords(output.substr(start, end - start));
    FinalScore score;
    if (words.size() == 5 && words[0] == "RESULT" && toInt(words[2], score.left_score) &&
        toInt(words[3], score.right_score)) {
      score.left_team = std::string(words[1]);
      score.right_team = std::string(words[4]);
      last = score;
    }
    start = end + 1;
  }
  return last;
}

std::optional<std::filesystem::path> findGameLog(const std::filesystem::path& dir) {
  std::error_code error;
  std::optional<std::filesystem::path> newest;
  std::filesystem::file_time_type newest_time{};
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const auto& path = entry.path();
    const std::string name = path.filename().string();
    const bool plain = path.extension() == ".rcg", gzipped = name.ends_with(".rcg.gz");
    if ((!plain && !gzipped) || name.starts_with("incomplete.")) continue;
    const auto time = entry.last_write_time(error);
    if (!newest || time > newest_time) {
      newest = path;
      newest_time = time;
    }
  }
  return newest;
}

}  // namespace pg::experiment
