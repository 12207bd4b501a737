// build/bin/player: one player of the team (see PlayerOptions for the command line).
#include <iostream>
#include <random>

#include "agent/player_agent.h"
#include "agent/player_options.h"
#include "formations/formation.h"

int main(int argc, char** argv) {
  const pg::OptionsResult parsed = pg::parsePlayerOptions(argc, argv);
  if (const auto* help = std::get_if<pg::HelpRequested>(&parsed)) {
    std::cout << help->text << "\n";
    return 0;
  }
  if (const auto* error = std::get_if<pg::OptionsError>(&parsed)) {
    std::cerr << "player: " << error->message << "\n" << error->usage << "\n";
    return 2;
  }
  const pg::PlayerOptions& options = std::get<pg::PlayerOptions>(parsed);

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
