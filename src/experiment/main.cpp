// experiment: plays games and runs the paper's learning and evaluation experiments (see README.md).
#include <iostream>
#include <string>
#include <vector>

#include "experiment/cli/command_line.h"
#include "experiment/cli/run_commands.h"
#include "experiment/run/interrupt.h"

int main(int argc, char** argv) {
  using namespace pg::experiment;
  InterruptFlag::install();
  const std::vector<std::string> args(argv + 1, argv + argc);
  return runCommand(parseCommandLine(args, locateInstall()), std::cout, std::cerr);
}
