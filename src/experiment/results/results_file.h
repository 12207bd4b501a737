#pragma once
// learn.csv / eval.csv on disk: read back what a killed run finished, and append rows durably.
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "experiment/results/game_record.h"

namespace pg::experiment {

struct LoadedResults {
  std::vector<GameRecord> records;  // every complete row, in file order
  std::uintmax_t valid_bytes = 0;   // length of the header plus the complete rows
  bool dropped_partial_row = false; // the last line was torn (no newline or malformed) and is ignored
};

// Reads a results file written by ResultsWriter. A missing or empty file gives no records. Throws
// std::runtime_error on a wrong header, a malformed row that is not the last one, or a game listed twice.
LoadedResults loadResults(const std::filesystem::path& file, const std::string& header);

// True when game `game` has a row.
bool hasGame(const LoadedResults& results, int game);

// Appends rows and makes each durable (write + fsync) before returning, so that a kill at any moment
// loses at most the row being written. Opening truncates a torn last row away. Thread-safe.
class ResultsWriter {
 public:
  ResultsWriter(const std::filesystem::path& file, const std::string& header);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  const LoadedResults& existing() const { return existing_; }
  void append(const GameRecord& record);

 private:
  void writeAll(const std::string& text);

  std::filesystem::path file_;
  LoadedResults existing_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace pg::experiment
