#include "experiment/report/figures.h"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "experiment/logs/episode_log.h"
#include "experiment/run/child_process.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

// Runs gnuplot on a script; true when it exited with 0.
bool runGnuplot(const std::vector<std::string>& args, const fs::path& output_log) {
  const fs::path program = findInPath("gnuplot");
  if (program.empty()) return false;
  try {
    ChildProcess gnuplot(LaunchSpec{program, args, output_log, {}, {}});
    for (int waited = 0; gnuplot.running() && waited < 600; ++waited)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (gnuplot.running()) gnuplot.stop();
    return gnuplot.exitCode() == 0;
  } catch (const std::exception&) {
    return false;
  }
}

// Five colours that stay apart on white (the default fifth one is a pale yellow).
constexpr const char* kWeightColours[5] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::string terminalLine(const std::string& terminal) {
  return terminal == "pngcairo" ? "set terminal pngcairo size 1000,650 enhanced font 'Sans,11'\n"
                                : "set terminal png size 1000,650\n";
}

}  // namespace

std::string gnuplotPngTerminal() {
  const fs::path log = fs::temp_directory_path() / ("experiment-gnuplot-probe-" + std::to_string(::getpid()));
  std::string terminal;
  if (runGnuplot({"-e", "set terminal pngcairo"}, log))
    terminal = "pngcairo";
  else if (runGnuplot({"-e", "set terminal png"}, log))
    terminal = "png";
  std::error_code error;
  fs::remove(log, error);
  return terminal;
}

std::string gnuplotPngHeader(const std::string& terminal, const fs::path& png) {
  return terminalLine(terminal) + "set output " + quoted(png) + "\n";
}

bool runGnuplotScript(const std::string& script, const fs::path& figure_dir, const std::string& name) {
  const fs::path file = figure_dir / (name + ".gp");
  writeFileAtomically(file, script);
  return runGnuplot({file.string()}, figure_dir / "gnuplot.log");
}

FigureResult drawLearningFigures(const fs::path& episode_dir, const fs::path& figure_dir, const fs::path& fig2,
                                 const fs::path& fig3, int fig3_unum) {
  FigureResult result;
  fs::create_directories(figure_dir);
  const auto logs = findEpisodeLogs(episode_dir);
  if (logs.empty()) {
    result.notes.push_back("no episode logs (mf_<unum>.csv) in " + episode_dir.string());
    return result;
  }
  const std::string terminal = gnuplotPngTerminal();
  if (terminal.empty()) {
    result.notes.push_back("gnuplot with a png terminal is not available; data files only");
  }

  std::ostringstream fig2_plot;
  bool first = true;
  for (const auto& [unum, file] : logs) {
    const auto rows = readEpisodeLog(file);
    std::vector<double> rewards;
    for (const auto& row : rows) rewards.push_back(row.reward);
    const fs::path data = figure_dir / ("r50_mf_" + std::to_string(unum) + ".dat");
    std::ofstream out(data);
    out << "# episode_count r50 (mean reward of the last 50 episodes) of midfielder " << unum << "\n";
    for (const auto& point : trailingMean(rewards, 50)) out << point.episode_count << ' ' << point.value << '\n';
    fig2_plot << (first ? "plot " : ", ") << quoted(data) << " using 1:2 with lines lw 2 title 'MF\\_" << unum << "'";
    first = false;

    if (unum != fig3_unum) continue;
    const fs::path weights = figure_dir / ("weights_mf_" + std::to_string(unum) + ".dat");
    std::ofstream wout(weights);
    wout << "# episode_count w1 w2 w3 w4 w5 of midfielder " << unum << "\n";
    long count = 0;
    for (const auto& row : rows) {
      wout << ++count;
      for (double w : row.weights) wout << ' ' << w;
      wout << '\n';
    }
  }
  if (terminal.empty()) return result;

  const std::string fig2_script = terminalLine(terminal) + "set output " + quoted(fig2) +
                                  "\nset title 'Fig. 2: r50 of the midfielders'\nset xlabel 'episodes'\n"
                                  "set ylabel 'r50 (mean reward of the last 50 episodes)'\nset key bottom right\n"
                                  "set grid\n" + fig2_plot.str() + "\n";
  writeFileAtomically(figure_dir / "fig2.gp", fig2_script);
  if (runGnuplot({(figure_dir / "fig2.gp").string()}, figure_dir / "gnuplot.log"))
    result.written.push_back(fig2);
  else
    result.notes.push_back("gnuplot failed on fig2.gp, see " + (figure_dir / "gnuplot.log").string());

  const fs::path weights = figure_dir / ("weights_mf_" + std::to_string(fig3_unum) + ".dat");
  if (!logs.count(fig3_unum)) {
    result.notes.push_back("no episode log of midfielder " + std::to_string(fig3_unum) + ": no Fig. 3");
    return result;
  }
  std::ostringstream fig3_script;
  fig3_script << terminalLine(terminal) << "set output " << quoted(fig3) << "\nset title 'Fig. 3: weights of MF\\_"
              << fig3_unum << "'\nset xlabel 'episodes'\nset ylabel 'weight'\nset key top left\nset grid\nplot ";
  for (int j = 1; j <= 5; ++j)
    fig3_script << (j > 1 ? ", " : "") << quoted(weights) << " using 1:" << j + 1 << " with lines lw 2 lc rgb '"
                << kWeightColours[j - 1] << "' title 'w" << j << "'";
  fig3_script << "\n";
  writeFileAtomically(figure_dir / "fig3.gp", fig3_script.str());
  if (runGnuplot({(figure_dir / "fig3.gp").string()}, figure_dir / "gnuplot.log"))
    result.written.push_back(fig3);
  else
    result.notes.push_back("gnuplot failed on fig3.gp, see " + (figure_dir / "gnuplot.log").string());
  return result;
}

}  // namespace pg::experiment
