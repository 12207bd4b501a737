#include "experiment/series/replay_page.h"

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "experiment/run/child_process.h"
#include "experiment/series/series_settings.h"

namespace pg::experiment {
namespace fs = std::filesystem;

bool writeReplayPage(const GameSettings& settings, const fs::path& game_dir) {
  std::error_code error;
  fs::path log;
  for (const auto& entry : fs::directory_iterator(game_dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".rcg") || name.ends_with(".rcg.gz")) log = entry.path();
  }
  if (log.empty()) return false;
  std::vector<std::string> args{log.string(), "--out", (game_dir / kReplayPageName).string()};
  if (fs::is_directory(game_dir / "decisions", error)) {
    args.push_back("--decisions");
    args.push_back((game_dir / "decisions").string());
  }
  const fs::path view_log = game_dir / "view.log";
  bool written = false;
  try {
    ChildProcess view(LaunchSpec{settings.working_dir / "scripts" / "view.sh", args, view_log, {}, settings.working_dir});
    while (view.running()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    written = view.exitCode() == 0;
  } catch (const std::exception&) {
    // no page: the game log is still there, and view.sh can be run on it later
  }
  // view.sh prints the page's path; only a failure's messages are worth keeping
  if (written) fs::remove(view_log, error);
  return written;
}

}  // namespace pg::experiment
