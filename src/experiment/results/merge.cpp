#include "experiment/results/merge.h"

#include <map>
#include <stdexcept>

#include "experiment/results/results_file.h"
#include "experiment/util/files.h"

namespace pg::experiment {

std::vector<GameRecord> mergeResults(const std::vector<std::filesystem::path>& inputs, const std::string& header) {
  std::map<int, std::pair<GameRecord, std::filesystem::path>> by_game;
  for (const auto& input : inputs) {
    if (!std::filesystem::is_regular_file(input)) throw std::runtime_error(input.string() + ": no such file");
    for (const GameRecord& r : loadResults(input, header).records) {
      const auto [it, inserted] = by_game.emplace(r.game, std::make_pair(r, input));
      if (!inserted && toCsvRow(it->second.first) != toCsvRow(r))
        throw std::runtime_error("game " + std::to_string(r.game) + " differs between " + it->second.second.string() +
                                 " and " + input.string());
    }
  }
  std::vector<GameRecord> rows;
  for (const auto& [game, entry] : by_game) rows.push_back(entry.first);
  return rows;
}

void writeResults(const std::filesystem::path& file, const std::string& header, const std::vector<GameRecord>& rows) {
  std::string text = header + '\n';
  for (const GameRecord& r : rows) text += toCsvRow(r) + '\n';
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  writeFileAtomically(file, text);
}

}  // namespace pg::experiment
