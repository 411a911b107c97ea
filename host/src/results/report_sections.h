/** @file
The per-type parts of the results report. Each experiment type is one small entry of
the table in report_sections.cpp: its section of key figures and tables, its key numbers
(shown at the top of its page and side by side by `polywear compare`), and optionally
the figures `polywear compare` overlays. A type without an entry gets the generic
section (summary keys, every figure, every table, heat maps of tidy maps). **/
#pragma once

#include <set>
#include <string>
#include <vector>

#include "results/report_page.h"

namespace polywear::report {

/** A page under construction with the folder it shows; figures shown are remembered so
that the generic part lists only the others. **/
struct SectionContext {
  const ReportFolder& folder;
  ReportPage& page;
  std::set<std::string> shown;

  /** Shows figures/STEM.png with a caption; says so when the folder has only its script
  (gnuplot missing) or nothing. **/
  void figure(const std::string& stem, const std::string& caption);
  /** Says what cannot be shown because summary.json lacks `key`. **/
  void missing(const std::string& what, const std::string& key);
};

struct KeyNumber {
  std::string label;
  Cell cell;
};

/** A run of a comparison: its folder and its short label ("A", "B", ...). **/
struct ComparedRun {
  const ReportFolder* folder;
  std::string label;
};

struct TypeReport {
  std::string type;
  void (*section)(SectionContext& ctx);
  std::vector<KeyNumber> (*key_numbers)(const ReportFolder& folder);
  /** Overlaid figures of several runs of the type; may be null. **/
  void (*overlay)(const std::vector<ComparedRun>& runs, ReportPage& page);
};

/** The entry of `type`; null for a type this polywear has no section for. **/
const TypeReport* findTypeReport(const std::string& type);

/** The summary's scalar keys (and short lists), flattened, as a table. **/
std::vector<KeyNumber> genericKeyNumbers(const ReportFolder& folder);

/** Figures not shown yet and heat maps of any tidy map table (speed_kmh, order,
tendency). **/
void genericSection(SectionContext& ctx);

/** The warnings of a run from its summary and tables: contact loss, the OOR limit,
transfer functions refreshed during an evolution, unstable sweep points, figures not
drawn. **/
void addRunWarnings(const ReportFolder& folder, ReportPage& page);

/** A heat map of `value` over the cells (x, y) of a tidy table: one row per cell, any
order, missing cells blank. The colour scale is symmetric about zero (blue below, red
above), for growth tendencies and growth ratios. At most ~200 distinct x and y values
are drawn (evenly thinned beyond). **/
Json heatMapSpec(const std::string& title, const std::string& x_label, const std::string& y_label,
                 const std::string& value_label, const std::vector<double>& x,
                 const std::vector<double>& y, const std::vector<double>& value);

/** The heat map of columns (x, y, value) of a CSV of the folder; a note instead when the
table is missing, too large or lacks a column. Returns whether it was drawn. **/
bool addHeatMapFromCsv(SectionContext& ctx, const std::string& csv, const std::string& x_column,
                       const std::string& y_column, const std::string& value_column,
                       const std::string& title, const std::string& x_label,
                       const std::string& y_label, const std::string& value_label);

}  // namespace polywear::report
