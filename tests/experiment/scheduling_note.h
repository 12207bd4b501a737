#pragma once
// What the stand-in server and player write about how they are scheduled, so that the tests can
// check the runner's choice (GameSpec::batch_scheduled_players): "policy=3" (3 = SCHED_BATCH), one
// file per process in GAME_DIR/scheduling/.
#include <sched.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace pg::experiment::testing {

inline void writeSchedulingNote(const std::filesystem::path& game_dir, const std::string& process) {
  const auto dir = game_dir / "scheduling";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (process + ".txt")) << "policy=" << ::sched_getscheduler(0) << "\n";
}

}  // namespace pg::experiment::testing
