/** @file
The results report: `index.html` in every results folder, a page a person reads in a
browser. It shows what the run was (title, description, type, the resolved
configuration as a tree, plug-ins with versions and files, seed, polywear version,
date, wall time), its status, the key figures and tables of its type, the warnings of
the run and links to every table. The page is self-contained: its styles, its script,
the chart library (ECharts, embedded at build time) and the data of its interactive
charts are inline, and the PNG figures are linked from figures/ beside it, so the folder
can be zipped and mailed and the page opened offline.

What the page cannot show (a folder of an older polywear, of a type this polywear does
not know, a table too large to embed) it says in place; an unknown type gets the
generic page: the summary keys as a table, every figure and every table.

`polywear compare` puts runs of one type side by side: the keys of their resolved
configurations that differ, their key numbers in one table, overlaid figures. **/
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "results/results_dir.h"

namespace polywear {

/** How a run ended, as `polywear run` records it in run_status.json: "running" when it
starts, "done" or "failed" (with the message) when it ends. A run killed on the way
keeps "running". **/
struct RunStatus {
  std::string status = "running";
  std::string error;
  std::string started_at;   ///< local time, ISO 8601
  double wall_time_s = -1;  ///< negative: not finished
};

/** Writes run_status.json (atomically). **/
void writeRunStatus(const ResultsDir& dir, const RunStatus& status);

/** The page of a results folder, from what the folder holds. **/
std::string buildReportHtml(const std::filesystem::path& dir);

/** Writes DIR/index.html atomically; throws on failure. **/
void writeReport(const ResultsDir& dir);

/** writeReport, but a failure is only a warning on stderr: a report must never fail
the run it reports on. Returns false after a warning. **/
bool writeReportOrWarn(const ResultsDir& dir) noexcept;

/** One key of two or more resolved configurations whose values differ. **/
struct ConfigDifference {
  std::string key;            ///< JSON pointer ("/wear/plugin")
  std::vector<Json> values;   ///< per run (null where absent)
  std::vector<bool> present;  ///< per run: whether the key is there at all
};

/** The keys (leaves, by JSON pointer) whose values differ between the resolved
configurations. Provenance is left out (the date, the experiment file, the overrides
that made the configuration: they differ between any two runs) except the polywear
version and what it says of each plug-in: a plug-in's version and file appear as keys
of its section ("/wear/version", "/wear/file"). **/
std::vector<ConfigDifference> findConfigDifferences(const std::vector<Json>& resolved);

/** The comparison page of results folders of one type, written as OUT/index.html.
Throws InputError when a folder is not a results folder or the types differ. **/
std::string buildComparisonHtml(const std::vector<std::filesystem::path>& dirs,
                                const std::filesystem::path& out);

}  // namespace polywear
