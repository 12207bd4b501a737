#include "experiment/logs/final_score.h"

#include <charconv>
#include <fstream>
#include <sstream>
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
  std::ifstream in(rcg, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || line.rfind("ULG", 0) != 0) return std::nullopt;
  std::optional<FinalScore> last;
  int last_show = -1;
  while (std::getline(in, line)) {
    if (line.rfind("(team ", 0) == 0) {
      if (auto score = parseTeamRecord(line)) last = std::move(score);
    } else if (const int cycle = showCycle(line); cycle >= 0) {
      last_show = cycle;
    }
  }
  if (last && last_show > last->cycle) last->cycle = last_show;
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
    if (path.extension() != ".rcg" || path.filename() == "incomplete.rcg") continue;
    const auto time = entry.last_write_time(error);
    if (!newest || time > newest_time) {
      newest = path;
      newest_time = time;
    }
  }
  return newest;
}

}  // namespace pg::experiment
