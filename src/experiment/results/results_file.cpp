#include "experiment/results/results_file.h"

#include "experiment/util/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>
#include <stdexcept>

namespace pg::experiment {
namespace {

std::runtime_error fileError(const std::filesystem::path& file, const std::string& what) {
  return std::runtime_error(file.string() + ": " + what);
}

}  // namespace

LoadedResults loadResults(const std::filesystem::path& file, const std::string& header) {
  LoadedResults loaded;
  const std::string text = readTextFile(file);
  if (text.empty()) return loaded;
  std::set<int> seen;
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    ++line_number;
    const std::size_t newline = text.find('\n', start);
    const bool complete = newline != std::string::npos;
    const std::string_view line(text.data() + start, (complete ? newline : text.size()) - start);
    const std::size_t next = complete ? newline + 1 : text.size();
    const bool is_last = next >= text.size();
    if (line_number == 1) {
      if (!complete) {  // even the header is torn: start afresh
        loaded.dropped_partial_row = true;
        return loaded;
      }
      if (line != header) throw fileError(file, "unexpected header '" + std::string(line) + "', expected '" + header + "'");
      loaded.valid_bytes = next;
    } else {
      const auto record = complete ? parseCsvRow(line) : std::nullopt;
      if (!record) {
        if (!is_last) throw fileError(file, "malformed row at line " + std::to_string(line_number));
        loaded.dropped_partial_row = true;
        return loaded;
      }
      if (!seen.insert(record->game).second)
        throw fileError(file, "game " + std::to_string(record->game) + " is listed twice");
      loaded.records.push_back(*record);
      loaded.valid_bytes = next;
    }
    start = next;
  }
  return loaded;
}

bool hasGame(const LoadedResults& results, int game) {
  return std::any_of(results.records.begin(), results.records.end(),
                     [game](const GameRecord& r) { return r.game == game; });
}

ResultsWriter::ResultsWriter(const std::filesystem::path& file, const std::string& header)
    : file_(file), existing_(loadResults(file, header)) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw fileError(file, std::strerror(errno));
  // Drop a torn last row (and anything after the last complete one) before appending.
  if (::ftruncate(fd_, static_cast<off_t>(existing_.valid_bytes)) != 0 ||
      ::lseek(fd_, 0, SEEK_END) < 0) {
    ::close(fd_);
    throw fileError(file, std::strerror(errno));
  }
  if (existing_.valid_bytes == 0) writeAll(header + '\n');
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::append(const GameRecord& record) {
  const std::lock_guard lock(mutex_);
  writeAll(toCsvRow(record) + '\n');
}

void ResultsWriter::writeAll(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw fileError(file_, std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw fileError(file_, std::strerror(errno));
}

}  // namespace pg::experiment
