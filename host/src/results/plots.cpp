#include "results/plots.h"

#include <stdexcept>

namespace polywear {

namespace {
std::size_t columnIndex(const CsvTable& t, const std::string& name,
                        const std::vector<std::string>& names) {
  (void)t;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i + 1;  // gnuplot columns count from 1
  throw std::out_of_range("no column '" + name + "' for the figure");
}
}  // namespace

bool renderLinePlots(const ResultsDir& dir, const std::string& name, const CsvTable& data,
                     const std::vector<LinePlot>& panels, int width_px, int panel_height_px) {
  // Only the columns the panels use go into the figure's data file.
  std::vector<std::string> used;
  auto use = [&](const std::string& c) {
    for (const std::string& u : used)
      if (u == c) return;
    used.push_back(c);
  };
  for (const LinePlot& p : panels) {
    use(p.x_column);
    for (const Series& s : p.series) use(s.column);
  }
  CsvTable subset;
  for (const std::string& c : used) subset.add(c, data.column(c));
  Figure fig(name, width_px, panel_height_px * static_cast<int>(panels.size()) + 40);
  const std::string file = fig.addData("data", subset);
  std::string script;
  if (panels.size() > 1) script += "set multiplot layout " + std::to_string(panels.size()) + ",1\n";
  script += "set key top right\n";
  for (const LinePlot& p : panels) {
    script += "set title " + gnuplotQuote(p.title) + "\nset xlabel " + gnuplotQuote(p.x_label) +
              "\nset ylabel " + gnuplotQuote(p.y_label) + "\n" + p.extra + "\nplot ";
    for (std::size_t i = 0; i < p.series.size(); ++i) {
      if (i) script += ", ";
      script += gnuplotQuote(file) + " using " +
                std::to_string(columnIndex(subset, p.x_column, used)) + ":" +
                std::to_string(columnIndex(subset, p.series[i].column, used)) +
                " with lines lw 1.5 title " + gnuplotQuote(p.series[i].label);
    }
    script += "\n";
    if (!p.extra.empty()) script += "unset logscale; unset object; unset label; set autoscale\n";
  }
  if (panels.size() > 1) script += "unset multiplot\n";
  fig.setScript(script);
  return fig.render(dir);
}

}  // namespace polywear
