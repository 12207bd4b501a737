#pragma once
// Series settings that play every game with the stand-in server and player programs.
#include <chrono>
#include <filesystem>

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

}  // namespace pg::experiment
