#include "experiment/report/replay_links.h"

#include <sstream>

#include "experiment/series/replay_page.h"

namespace pg::experiment {
namespace fs = std::filesystem;

std::string replayLinksMarkdown(const fs::path& run, const std::vector<int>& checkpoints) {
  std::ostringstream links;
  int count = 0;
  for (const int n : checkpoints) {
    const fs::path page = fs::path("eval") / std::to_string(n) / "games" / "eval_001" / kReplayPageName;
    std::error_code error;
    if (!fs::exists(run / page, error)) continue;
    links << (count++ > 0 ? " · " : "") << "[N = " << n << "](" << page.generic_string() << ")";
  }
  if (count == 0) return {};
  return "Replays of the first evaluation game of each N, with the evaluated midfielders' decisions on the "
         "field (open in a browser): " + links.str() + ".\n\n";
}

}  // namespace pg::experiment
