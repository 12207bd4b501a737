#pragma once
// One plain-text weights file per midfielder, loaded at start and written atomically (temp file in the
// same directory, fsync, rename, fsync of the directory), so a killed run leaves either the old or the
// new file, never a torn one. Format (version 1):
//   passgrad-weights 1
//   unum 8
//   weights <w1> <w2> <w3> <w4> <w5>
//   games_learned <n>
//   episodes_learned <n>
//   recent_rewards <r1> ... <rn>
//   end
// The closing "end" makes a file cut short detectable even when the cut falls after a digit. Lines
// starting with '#' and blank lines are ignored; every key exactly once, except recent_rewards: at most
// once, absent in files written before the reward baseline existed (they load with an empty window).
// recent_rewards holds the rewards of the last n <= kRewardWindowSize learned episodes, oldest first
// (the running_mean baseline's window, reward_baseline.h); it is always written, with n = 0 too.
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "learning/boltzmann_policy.h"

namespace pg::learning {

inline constexpr int kWeightsFileVersion = 1;

struct WeightsRecord {
  int unum = 0;
  Weights weights{};
  long games_learned = 0;
  long episodes_learned = 0;
  std::vector<double> recent_rewards;  // oldest first, at most kRewardWindowSize
  bool operator==(const WeightsRecord&) const = default;
};

class WeightsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The file of midfielder `unum` in `dir`: <dir>/midfielder_<unum>.weights
std::filesystem::path weightsPath(const std::filesystem::path& dir, int unum);

std::string formatWeights(const WeightsRecord& record);
// Throws WeightsFileError naming `source` and the line for any malformed content.
WeightsRecord parseWeights(std::string_view text, std::string_view source);

// nullopt when the file does not exist; WeightsFileError when it cannot be read or is malformed, or
// when it belongs to another uniform number.
std::optional<WeightsRecord> loadWeights(const std::filesystem::path& path, int expected_unum);

// Stages of an atomic write, reported to a test hook (which may throw or end the process there).
enum class WriteStage { TempPartlyWritten, TempSynced, Renamed };
using WriteHook = std::function<void(WriteStage)>;

// Writes `content` to `path` atomically; creates the directory. Throws WeightsFileError on failure
// (the old file is then untouched and the temp file removed).
void writeFileAtomically(const std::filesystem::path& path, std::string_view content,
                         const WriteHook& hook = {});
void saveWeights(const std::filesystem::path& path, const WeightsRecord& record, const WriteHook& hook = {});

}  // namespace pg::learning
