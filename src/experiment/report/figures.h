#pragma once
// Fig. 2 (r50 of every midfielder against episode count) and Fig. 3 (w1..w5 of midfielder 8 against
// episode count) from the episode logs, drawn by gnuplot.
#include <filesystem>
#include <string>
#include <vector>

namespace pg::experiment {

struct FigureResult {
  std::vector<std::filesystem::path> written;  // PNGs made
  std::vector<std::string> notes;              // what could not be drawn, and why
};

// Writes the data files and gnuplot scripts into `figure_dir` and the PNGs to `fig2` / `fig3`.
FigureResult drawLearningFigures(const std::filesystem::path& episode_dir, const std::filesystem::path& figure_dir,
                                 const std::filesystem::path& fig2, const std::filesystem::path& fig3,
                                 int fig3_unum = 8);

// "pngcairo" when this gnuplot has it, else "png"; empty when gnuplot cannot be run.
std::string gnuplotPngTerminal();

// The first lines of a gnuplot script for a 1000x650 PNG on `terminal` (from gnuplotPngTerminal).
std::string gnuplotPngHeader(const std::string& terminal, const std::filesystem::path& png);

// Writes `script` to <figure_dir>/<name>.gp and runs gnuplot on it; true when gnuplot succeeded
// (its output goes to <figure_dir>/gnuplot.log).
bool runGnuplotScript(const std::string& script, const std::filesystem::path& figure_dir, const std::string& name);

}  // namespace pg::experiment
