/** @file
The building blocks of the results report (report.h): a results folder read back from
disk (ReportFolder), CSV tables read back (CsvData), and a self-contained HTML page
(ReportPage) whose tables, figures and notes are static HTML and whose interactive
charts are JSON specifications drawn by the embedded script (report_assets/report.js)
with the embedded ECharts library. **/
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"

namespace polywear::report {

/** A CSV table of a results folder read back: column names and cells as text. **/
class CsvData {
 public:
  /** Empty (with the reason in `why`) when the file is missing, larger than `max_bytes`
  or has no header line. **/
  static std::optional<CsvData> read(const std::filesystem::path& file, std::uintmax_t max_bytes,
                                     std::string* why = nullptr);
  /** The column names alone (the header line); empty when unreadable. **/
  static std::vector<std::string> readHeader(const std::filesystem::path& file);
  const std::vector<std::string>& names() const { return names_; }
  bool has(const std::string& column) const;
  std::size_t rows() const { return cells_.size(); }
  /** The column as numbers; empty or unreadable cells are NaN. Empty if no such column. **/
  std::vector<double> numbers(const std::string& column) const;
  std::vector<std::string> text(const std::string& column) const;

 private:
  int indexOf(const std::string& column) const;
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> cells_;
};

/** What a results folder holds, read once. Missing or unreadable files leave their
value null and say why in `problems`. **/
struct ReportFolder {
  std::filesystem::path dir;
  Json resolved;    ///< resolved.json
  Json summary;     ///< summary.json
  Json run_status;  ///< run_status.json (how the run ended; written by `polywear run`)
  std::vector<std::string> problems;
  std::vector<std::string> csv_files;  ///< relative to dir, sorted
  std::vector<std::string> figures;    ///< "figures/NAME.png", sorted
  std::vector<std::string> undrawn;    ///< figure scripts without their PNG

  /** summary.type, else resolved.type, else "". **/
  std::string type() const;
  /** A value of summary.json by JSON pointer; null when absent. **/
  const Json* find(const std::string& pointer) const;
  /** A CSV of the folder, read if it is not too large for a page. **/
  std::optional<CsvData> csv(const std::string& name, std::string* why = nullptr) const;
  bool hasFigure(const std::string& stem) const;
};

ReportFolder readFolder(const std::filesystem::path& dir);

/** One cell of a table. `path` is the JSON pointer into summary.json of the value shown
(rendered as data-summary-path), so that the page can be checked against the file. **/
struct Cell {
  std::string text;
  std::string path;
  bool number = false;
  std::string css;  ///< extra class of the cell
  std::string run;  ///< label of the run it belongs to, on a comparison page
};

std::string escapeHtml(const std::string& text);
/** A number for a page: 4 significant digits, exponent outside [1e-3, 1e6). **/
std::string formatShort(double value, int significant = 4);
/** A cell showing summary value `pointer` (a number with `unit`, or text); "n/a" with no
path when it is absent. **/
Cell summaryCell(const ReportFolder& folder, const std::string& pointer,
                 const std::string& unit = "");
Cell textCell(const std::string& text);
Cell numberCell(double value, const std::string& unit = "");

class ReportPage {
 public:
  /** `kind` is the small line above the title ("polywear results: evolution"). **/
  ReportPage(std::string title, std::string kind);

  /** Under the title, before the sections (description, status). **/
  void addHeader(const std::string& html) { header_ += html; }
  void addWarning(const std::string& text);
  bool hasWarnings() const { return !warnings_.empty(); }

  void beginSection(const std::string& title, const std::string& id = "");
  void endSection();
  void heading(const std::string& text);  ///< h3
  void paragraph(const std::string& text);
  void note(const std::string& text);  ///< what the page cannot show, and why
  void html(const std::string& raw) { body_ += raw; }
  void table(const std::vector<std::string>& header, const std::vector<std::vector<Cell>>& rows,
             const std::string& caption = "", const std::vector<std::string>& row_classes = {});
  void image(const std::string& src, const std::string& caption);
  /** An interactive chart (report.js draws `spec`); `css` sizes it ("small", "tall"). **/
  void chart(const Json& spec, const std::string& css = "");
  /** Charts side by side: open, add charts, close. **/
  void beginRow() { body_ += "<div class=\"charts-2\">"; }
  void endRow() { body_ += "</div>"; }

  /** The whole document: styles, data, ECharts and the page script inline. **/
  std::string render(const std::string& footer) const;

 private:
  std::string title_, kind_, header_, body_;
  std::vector<std::string> warnings_;
  Json charts_ = Json::array();
};

/** A collapsible tree of a JSON value (the resolved configuration). **/
std::string jsonTreeHtml(const Json& value, const std::string& root_label);

}  // namespace polywear::report
