#include "learning/decision_log.h"

#include <sstream>
#include <stdexcept>

#include "learning/number_text.h"

namespace pg::learning {

DecisionLog::DecisionLog(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::string header;
  if (std::ifstream in(path); in) std::getline(in, header);
  if (!header.empty() && header != kHeader)
    throw std::runtime_error("decision log: " + path.string() + " has another header: '" + header + "'");
  out_.open(path, std::ios::app | std::ios::binary);
  if (!out_) throw std::runtime_error("decision log: cannot open " + path.string() + " for appending");
  if (header.empty()) out_ << kHeader << '\n' << std::flush;
}

std::string DecisionLog::formatRow(const DecisionLogRow& row) {
  std::ostringstream out;
  out << row.cycle << ',' << row.options << ',' << (row.dribble ? "dribble" : "pass") << ','
      << row.receiver_unum.value_or(-1) << ',' << shortestText(row.passer.x()) << ','
      << shortestText(row.passer.y()) << ',' << shortestText(row.target.x()) << ',' << shortestText(row.target.y())
      << ',' << shortestText(row.probability);
  for (double u : row.chosen) out << ',' << shortestText(u);
  return out.str();
}

void DecisionLog::append(const DecisionLogRow& row) {
  out_ << formatRow(row) << '\n' << std::flush;
  if (!out_) throw std::runtime_error("decision log: cannot write " + path_.string());
}

}  // namespace pg::learning
