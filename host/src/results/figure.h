/** @file
Figures as gnuplot scripts plus their data, rendered to PNG. Each figure is
self-contained in figures/: NAME.gp reads only files beside it, so `polywear plot`
(or `gnuplot NAME.gp` in that folder) redraws it. **/
#pragma once

#include <string>
#include <vector>

#include "results/results_dir.h"

namespace polywear {

class Figure {
 public:
  /** `name` is the file stem; width and height in pixels. **/
  explicit Figure(std::string name, int width_px = 1000, int height_px = 650);

  /** Data file written beside the script as NAME_<suffix>.dat; returns its file name
  for use in the script. **/
  std::string addData(const std::string& suffix, const CsvTable& table);

  /** gnuplot commands after the terminal and output lines. **/
  void setScript(std::string commands) { script_ = std::move(commands); }

  /** Writes data and script and runs gnuplot. Returns false (after a warning on
  stderr) if gnuplot is missing or fails; the script and data stay for later. **/
  bool render(const ResultsDir& dir) const;

  /** render() in two halves: start() writes data and script and starts gnuplot, finish()
  waits for it and puts the picture in place (see renderFigures). **/
  struct Rendering {
    int pid = -1;
    std::string tmp_png, tmp_gp;
  };
  Rendering start(const ResultsDir& dir) const;
  bool finish(const ResultsDir& dir, const Rendering& r) const;

 private:
  std::string name_;
  int width_, height_;
  std::vector<std::pair<std::string, std::string>> data_;  // file name, content
  std::string script_;
};

/** Renders the figures, their gnuplots running side by side; returns the number that
failed (each with a warning, as render()). **/
int renderFigures(const ResultsDir& dir, const std::vector<Figure>& figures);

/** Runs gnuplot on every script in a figures folder; returns the number that failed. **/
int renderFigureScripts(const std::filesystem::path& figures_dir);

/** Quote a string for a gnuplot script. **/
std::string gnuplotQuote(const std::string& s);

}  // namespace polywear
