// parseCommandLine: the command's name picks its parser (command_parsers.h); what a parser refuses
// comes back as a UsageError with that command's usage line.
#include "experiment/cli/command_line.h"

#include <algorithm>
#include <boost/program_options/errors.hpp>
#include <cctype>
#include <functional>

#include "experiment/cli/command_parsers.h"
#include "experiment/cli/command_usage.h"
#include "experiment/cli/option_checks.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

// "1,2,3" -> {1, 2, 3}: items of one to six digits; nullopt for anything else.
std::optional<std::vector<int>> parseNumberList(const std::string& text) {
  std::vector<int> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = text.substr(start, comma - start);
    if (item.empty() || item.size() > 6 ||
        !std::all_of(item.begin(), item.end(), [](unsigned char ch) { return std::isdigit(ch); }))
      return std::nullopt;
    values.push_back(std::stoi(item));
    start = comma + 1;
  }
  return values;
}

}  // namespace

InstallPaths locateInstall() {
  InstallPaths paths;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  paths.bin_dir = error ? fs::current_path() : exe.parent_path();
  // build/bin/experiment -> the project root two levels up, recognised by its conf/ folder.
  const fs::path guess = paths.bin_dir.parent_path().parent_path();
  paths.root = fs::is_directory(guess / "conf") ? guess : fs::current_path();
  return paths;
}

std::optional<std::vector<int>> parseCheckpointList(const std::string& text) {
  auto values = parseNumberList(text);
  if (values && std::adjacent_find(values->begin(), values->end(), std::greater_equal<>()) != values->end())
    return std::nullopt;
  return values;
}

std::optional<std::vector<int>> parseSeedList(const std::string& text) {
  auto values = parseNumberList(text);
  if (!values) return std::nullopt;
  for (auto it = values->begin(); it != values->end(); ++it)
    if (*it < 1 || std::find(values->begin(), it, *it) != it) return std::nullopt;
  return values;
}

bool validTeamName(const std::string& name) {
  if (name.empty() || name.size() > 15) return false;
  return std::all_of(name.begin(), name.end(),
                     [](unsigned char ch) { return std::isalnum(ch) || ch == '-' || ch == '_'; });
}

Command parseCommandLine(const std::vector<std::string>& args, const InstallPaths& install) {
  using cli::kProgramUsage;
  if (args.empty()) return UsageError{"no command given", kProgramUsage};
  const std::string command = args.front();
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (command == "play") return cli::parsePlay(rest, install);
    if (command == "learn") return cli::parseLearn(rest, install);
    if (command == "evaluate") return cli::parseEvaluate(rest, install);
    if (command == "table1") return cli::parseTable1(rest, install);
    if (command == "ablation") return cli::parseAblation(rest, install);
    if (command == "policies") return cli::parsePolicies(rest, install);
    if (command == "report") return cli::parseReport(rest);
    if (command == "merge") return cli::parseMerge(rest);
    if (command == "submit") return cli::parseSubmit(rest, install);
    if (command == "--help" || command == "help" || command == "-h") return HelpText{kProgramUsage};
    return UsageError{"unknown command '" + command + "'", kProgramUsage};
  } catch (const boost::program_options::error& e) {
    return UsageError{e.what(), cli::usageOf(command)};
  } catch (const cli::ParseFailure& e) {
    return UsageError{e.message, cli::usageOf(command)};
  }
}

}  // namespace pg::experiment
