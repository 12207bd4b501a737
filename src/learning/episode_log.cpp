#include "learning/episode_log.h"

#include "learning/number_text.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pg::learning {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

template <typename T>
T number(const std::string& text, const char* column) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end)
    throw std::runtime_error(std::string("episode log: column ") + column + " is not a number: '" + text + "'");
  return value;
}

}  // namespace

std::string EpisodeLog::formatRow(const EpisodeLogRow& row) {
  std::ostringstream out;
  out << row.episode << ',' << row.begin << ',' << row.end << ',' << row.length << ',' << shortestText(row.reward)
      << ',' << row.decisions;
  for (double w : row.weights) out << ',' << shortestText(w);
  return out.str();
}

EpisodeLogRow EpisodeLog::parseRow(const std::string& line) {
  const auto f = splitCsv(line);
  if (f.size() != 6 + kHeuristicCount)
    throw std::runtime_error("episode log: expected 11 columns, got " + std::to_string(f.size()) + " in '" + line + "'");
  EpisodeLogRow row;
  row.episode = number<long>(f[0], "episode");
  row.begin = number<int>(f[1], "begin");
  row.end = number<int>(f[2], "end");
  row.length = number<int>(f[3], "L");
  row.reward = number<double>(f[4], "r");
  row.decisions = number<std::size_t>(f[5], "decisions");
  for (std::size_t j = 0; j < kHeuristicCount; ++j) row.weights[j] = number<double>(f[6 + j], "w");
  return row;
}

// On resume the existing rows are read once to check the header and continue the numbering. A last
// line without its newline (the run died mid-row) is cut off, so the next row starts on its own line.
EpisodeLog::EpisodeLog(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::string content;
  if (std::filesystem::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("episode log: cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    content = text.str();
  }
  const auto last_newline = content.rfind('\n');
  const std::size_t complete = last_newline == std::string::npos ? 0 : last_newline + 1;
  if (complete < content.size()) {
    std::filesystem::resize_file(path, complete, ec);
    if (ec) throw std::runtime_error("episode log: cannot cut the torn last row of " + path.string());
    content.resize(complete);
  }
  std::istringstream lines(content);
  std::string header;
  const bool need_header = !std::getline(lines, header);
  if (!need_header && header != kHeader)
    throw std::runtime_error("episode log: " + path.string() + " has another header: '" + header + "'");
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) next_episode_ = parseRow(line).episode + 1;
  out_.open(path, std::ios::app | std::ios::binary);
  if (!out_) throw std::runtime_error("episode log: cannot open " + path.string() + " for appending");
  if (need_header) out_ << kHeader << '\n' << std::flush;
}

void EpisodeLog::append(int begin, int end, double reward, std::size_t decisions, const Weights& weights) {
  const EpisodeLogRow row{next_episode_, begin, end, end - begin, reward, decisions, weights};
  out_ << formatRow(row) << '\n' << std::flush;
  if (!out_) throw std::runtime_error("episode log: cannot write " + path_.string());
  ++next_episode_;
}

}  // namespace pg::learning
