#include "learning/weights_store.h"

#include "learning/number_text.h"
#include "learning/reward_baseline.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace pg::learning {
namespace {

[[noreturn]] void fail(std::string_view source, int line, const std::string& what) {
  throw WeightsFileError(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string> words(std::string_view line) {
  std::vector<std::string> out;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

template <typename T>
bool parseNumber(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

std::string errnoText() { return std::strerror(errno); }

// Writes all of `data` to `fd`, retrying short writes and EINTR.
bool writeAll(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

void fsyncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw WeightsFileError("cannot open directory " + dir.string() + ": " + errnoText());
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw WeightsFileError("cannot fsync directory " + dir.string() + ": " + errnoText());
}

}  // namespace

std::filesystem::path weightsPath(const std::filesystem::path& dir, int unum) {
  return dir / ("midfielder_" + std::to_string(unum) + ".weights");
}

std::string formatWeights(const WeightsRecord& record) {
  std::ostringstream out;
  out << "passgrad-weights " << kWeightsFileVersion << "\n";
  out << "# pass-selection weights w1..w5 of one midfielder (U1 pass course, U2 nearest opponent,\n"
         "# U3 crowding, U4 attack, U5 certainty); see docs/method.md\n";
  out << "unum " << record.unum << "\n";
  out << "weights";
  for (double w : record.weights) out << ' ' << shortestText(w);
  out << "\n";
  out << "games_learned " << record.games_learned << "\n";
  out << "episodes_learned " << record.episodes_learned << "\n";
  out << "recent_rewards";
  for (double r : record.recent_rewards) out << ' ' << shortestText(r);
  out << "\n";
  out << "end\n";
  return out.str();
}

WeightsRecord parseWeights(std::string_view text, std::string_view source) {
  WeightsRecord record;
  bool have_header = false, have_unum = false, have_weights = false, have_games = false, have_episodes = false;
  bool have_recent = false, have_end = false;
  int line_no = 0;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto w = words(line);
    if (w.empty() || w[0].starts_with('#')) continue;
    if (!have_header) {
      if (w.size() != 2 || w[0] != "passgrad-weights")
        fail(source, line_no, "expected the header 'passgrad-weights " + std::to_string(kWeightsFileVersion) + "'");
      int version = 0;
      if (!parseNumber(w[1], version) || version != kWeightsFileVersion)
        fail(source, line_no, "unsupported weights file version '" + w[1] + "'");
      have_header = true;
      continue;
    }
    const std::string& key = w[0];
    if (have_end) fail(source, line_no, "content after 'end'");
    auto once = [&](bool& seen) {
      if (seen) fail(source, line_no, "duplicate key '" + key + "'");
      seen = true;
    };
    if (key == "unum") {
      once(have_unum);
      if (w.size() != 2 || !parseNumber(w[1], record.unum)) fail(source, line_no, "expected 'unum <integer>'");
    } else if (key == "weights") {
      once(have_weights);
      if (w.size() != 1 + kHeuristicCount) fail(source, line_no, "expected 5 weights");
      for (std::size_t j = 0; j < kHeuristicCount; ++j)
        if (!parseNumber(w[1 + j], record.weights[j]) || !std::isfinite(record.weights[j]))
          fail(source, line_no, "weight " + std::to_string(j + 1) + " is not a finite number: '" + w[1 + j] + "'");
    } else if (key == "games_learned" || key == "episodes_learned") {
      const bool games = key == "games_learned";
      once(games ? have_games : have_episodes);
      long& value = games ? record.games_learned : record.episodes_learned;
      if (w.size() != 2 || !parseNumber(w[1], value) || value < 0)
        fail(source, line_no, "expected '" + key + " <non-negative integer>'");
    } else if (key == "recent_rewards") {
      once(have_recent);
      if (w.size() - 1 > kRewardWindowSize)
        fail(source, line_no, "at most " + std::to_string(kRewardWindowSize) + " recent rewards, got " +
                                  std::to_string(w.size() - 1));
      for (std::size_t i = 1; i < w.size(); ++i) {
        double r = 0.0;
        if (!parseNumber(w[i], r) || !std::isfinite(r))
          fail(source, line_no, "recent reward " + std::to_string(i) + " is not a finite number: '" + w[i] + "'");
        record.recent_rewards.push_back(r);
      }
    } else if (key == "end") {
      if (w.size() != 1) fail(source, line_no, "expected 'end' alone");
      have_end = true;
    } else {
      fail(source, line_no, "unknown key '" + key + "'");
    }
  }
  if (!have_header) fail(source, line_no, "empty weights file (no header)");
  const char* missing = !have_unum ? "unum" : !have_weights ? "weights" : !have_games ? "games_learned"
                        : !have_episodes ? "episodes_learned" : nullptr;
  if (missing) fail(source, line_no, std::string("missing key '") + missing + "'");
  if (!have_end) fail(source, line_no, "missing the final 'end' line (file cut short?)");
  return record;
}

std::optional<WeightsRecord> loadWeights(const std::filesystem::path& path, int expected_unum) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    if (ec) throw WeightsFileError("cannot check " + path.string() + ": " + ec.message());
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WeightsFileError("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw WeightsFileError("cannot read " + path.string());
  WeightsRecord record = parseWeights(text.str(), path.string());
  if (record.unum != expected_unum)
    throw WeightsFileError(path.string() + ": holds the weights of number " + std::to_string(record.unum) +
                           ", expected " + std::to_string(expected_unum));
  return record;
}

// The temp file sits in the target's directory (rename is atomic only within one file system) and
// carries the pid, so two processes never share one. Sequence: write, fsync(file), rename, fsync(dir).
void writeFileAtomically(const std::filesystem::path& path, std::string_view content, const WriteHook& hook) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw WeightsFileError("cannot create directory " + dir.string() + ": " + ec.message());
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(::getpid());

  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WeightsFileError("cannot create " + temp.string() + ": " + errnoText());
  auto abandon = [&](const std::string& what) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw WeightsFileError(what);
  };
  const std::size_t half = content.size() / 2;
  if (!writeAll(fd, content.substr(0, half))) abandon("cannot write " + temp.string() + ": " + errnoText());
  if (hook) {
    try {
      hook(WriteStage::TempPartlyWritten);
    } catch (...) {
      ::close(fd);
      ::unlink(temp.c_str());
      throw;
    }
  }
  if (!writeAll(fd, content.substr(half))) abandon("cannot write " + temp.string() + ": " + errnoText());
  if (::fsync(fd) != 0) abandon("cannot fsync " + temp.string() + ": " + errnoText());
  if (::close(fd) != 0) {
    ::unlink(temp.c_str());
    throw WeightsFileError("cannot close " + temp.string() + ": " + errnoText());
  }
  if (hook) {
    try {
      hook(WriteStage::TempSynced);
    } catch (...) {
      ::unlink(temp.c_str());
      throw;
    }
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string what = "cannot rename " + temp.string() + " to " + path.string() + ": " + errnoText();
    ::unlink(temp.c_str());
    throw WeightsFileError(what);
  }
  fsyncDirectory(dir);
  if (hook) hook(WriteStage::Renamed);
}

void saveWeights(const std::filesystem::path& path, const WeightsRecord& record, const WriteHook& hook) {
  writeFileAtomically(path, formatWeights(record), hook);
}

}  // namespace pg::learning
