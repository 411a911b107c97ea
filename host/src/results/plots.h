/** @file Common figure shapes built on Figure: line plots of table columns. **/
#pragma once

#include <string>
#include <vector>

#include "results/figure.h"

namespace polywear {

struct Series {
  std::string column;  ///< y column of the table
  std::string label;   ///< legend entry
};

struct LinePlot {
  std::string name;  ///< file stem in figures/
  std::string title;
  std::string x_column;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  std::string extra;  ///< more gnuplot commands (ranges, log scales, objects)
};

/** One panel per plot, stacked in one PNG (multiplot) when more than one is given. **/
bool renderLinePlots(const ResultsDir& dir, const std::string& name, const CsvTable& data,
                     const std::vector<LinePlot>& panels, int width_px = 1100,
                     int panel_height_px = 300);

}  // namespace polywear
