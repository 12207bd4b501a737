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

}  // namespace pg::experiment
