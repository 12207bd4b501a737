#pragma once
// Series settings that play every game with the stand-in server and player programs.
#include <chrono>
#include <filesystem>
#include <string>

#include "experiment/series/series_settings.h"

namespace pg::experiment {

inline GameSettings fakeSettings(const std::filesystem::path& root) {
  GameSettings s;
  s.server = EXPERIMENT_FAKE_SERVER;
  s.player = EXPERIMENT_FAKE_PLAYER;
  s.working_dir = root;
  s.half_time = 10.0;
  s.timeout = std::chrono::seconds(20);
  return s;
}

// The same programs, half time and time limit as options of a game command, for tests that run the
// experiment program itself (e.g. " --server F --player P --half-time 10 --timeout 20").
inline std::string fakeGameOptions() {
  return std::string(" --server ") + EXPERIMENT_FAKE_SERVER + " --player " + EXPERIMENT_FAKE_PLAYER +
         " --half-time 10 --timeout 20";
}

}  // namespace pg::experiment
