// build/bin/player: one player of the team (see PlayerOptions for the command line).
#include <filesystem>
#include <iostream>
#include <random>

#include "agent/player_agent.h"
#include "agent/player_options.h"
#include "formations/formation.h"

namespace {
// The project folder when the program runs as <root>/build*/bin/player, for finding conf/ from anywhere.
std::string projectRoot() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().parent_path().parent_path().string();
}
}  // namespace

int main(int argc, char** argv) {
  const pg::OptionsResult parsed = pg::parsePlayerOptions(argc, argv, projectRoot());
  if (const auto* help = std::get_if<pg::HelpRequested>(&parsed)) {
    std::cout << help->text << "\n";
    return 0;
  }
  if (const auto* error = std::get_if<pg::OptionsError>(&parsed)) {
    std::cerr << "player: " << error->message << "\n" << error->usage << "\n";
    return 2;
  }
  pg::PlayerOptions options = std::get<pg::PlayerOptions>(parsed);
  options.handle_stop_signals = true;

  auto formations = pg::loadFormations(options.formations);
  if (const auto* error = std::get_if<pg::FormationLoadError>(&formations)) {
    std::cerr << "player: " << error->message << "\n";
    return 2;
  }
  // Without --seed each run differs; the seed is printed so that a run can be repeated.
  const std::uint64_t seed = options.seed ? *options.seed : std::random_device{}();
  std::cerr << "player: seed " << seed << "\n";
  try {
    pg::PlayerAgent agent(options, std::get<pg::FormationSet>(std::move(formations)), seed);
    return agent.run();
  } catch (const std::exception& e) {
    std::cerr << "player: " << e.what() << "\n";
    return 1;
  }
}
