#include "learning/decision_log.h"

#include <sstream>
#include <stdexcept>

#include "learning/number_text.h"

namespace pg::learning {
namespace {

// Opens `path` for appending; a new or empty file gets `header`, a file with another header is refused.
std::ofstream openCsvForAppend(const std::filesystem::path& path, const char* header) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::string existing;
  if (std::ifstream in(path); in) std::getline(in, existing);
  if (!existing.empty() && existing != header)
    throw std::runtime_error("decision log: " + path.string() + " has another header: '" + existing + "'");
  std::ofstream out(path, std::ios::app | std::ios::binary);
  if (!out) throw std::runtime_error("decision log: cannot open " + path.string() + " for appending");
  if (existing.empty()) out << header << '\n' << std::flush;
  return out;
}

}  // namespace

std::filesystem::path decisionOptionsLogPath(const std::filesystem::path& decision_log) {
  return decision_log.parent_path() / "options" / decision_log.filename();
}

std::filesystem::path decisionEpisodesLogPath(const std::filesystem::path& decision_log) {
  return decision_log.parent_path() / "episodes" / decision_log.filename();
}

DecisionLog::DecisionLog(const std::filesystem::path& path)
    : path_(path),
      out_(openCsvForAppend(path, kHeader)),
      options_out_(openCsvForAppend(decisionOptionsLogPath(path), kOptionsHeader)) {}

std::string DecisionLog::formatRow(const DecisionLogRow& row) {
  std::ostringstream out;
  out << row.cycle << ',' << row.options << ',' << (row.dribble ? "dribble" : "pass") << ','
      << row.receiver_unum.value_or(-1) << ',' << shortestText(row.passer.x()) << ','
      << shortestText(row.passer.y()) << ',' << shortestText(row.target.x()) << ',' << shortestText(row.target.y())
      << ',' << shortestText(row.probability);
  for (double u : row.chosen) out << ',' << shortestText(u);
  return out.str();
}

std::string DecisionLog::formatOptionRow(int cycle, std::size_t index, const DecisionOption& option) {
  std::ostringstream out;
  out << cycle << ',' << index << ',' << option.receiver_unum.value_or(-1) << ',' << shortestText(option.target.x())
      << ',' << shortestText(option.target.y()) << ',' << shortestText(option.probability) << ','
      << (option.chosen ? 1 : 0);
  for (double u : option.u) out << ',' << shortestText(u);
  return out.str();
}

void DecisionLog::append(const DecisionLogRow& row) {
  out_ << formatRow(row) << '\n' << std::flush;
  if (!out_) throw std::runtime_error("decision log: cannot write " + path_.string());
  if (row.all_options.empty()) return;
  for (std::size_t i = 0; i < row.all_options.size(); ++i)
    options_out_ << formatOptionRow(row.cycle, i, row.all_options[i]) << '\n';
  options_out_ << std::flush;
  if (!options_out_) throw std::runtime_error("decision log: cannot write " + decisionOptionsLogPath(path_).string());
}

}  // namespace pg::learning
