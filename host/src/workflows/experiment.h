/** @file
Experiment types and the configuration of an experiment file.

An experiment file is one JSON object whose "type" names an experiment type; the type
declares the schema of the whole file (the shared sections come from simulation_case.h),
and a function that runs it and writes the results folder. **/
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "plugins/plugin_host.h"
#include "results/results_dir.h"

namespace polywear {

struct RunOptions {
  std::optional<std::filesystem::path> out_dir;
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  int jobs = 1;
  bool resume = false;
  bool overwrite = false;  ///< remove the files of an earlier run in out_dir first
  bool quiet = false;
};

/** What a running experiment gets. **/
struct RunContext {
  const Json& config;  ///< resolved configuration (defaults filled in)
  const PluginHost& plugins;
  const ResultsDir& results;
  const RunOptions& options;
  Progress& progress;
};

struct ExperimentType {
  std::string name;
  std::string summary;
  /** Schema of the whole experiment file. **/
  Json (*schema)();
  /** Cross-field checks after the schema (e.g. "either A or B"); may be null. **/
  void (*check)(const Json& config, Diagnostics& diag);
  /** Runs the experiment; writes summary.json and the rest of the results. Throws
  RunError (exit 3) when the run fails; finished work must already be on disk. **/
  void (*run)(RunContext& ctx);
};

/** All experiment types, in the order `polywear --help` lists them. **/
const std::vector<ExperimentType>& experimentTypes();

/** A loaded, validated experiment. **/
struct Experiment {
  Json config;  ///< resolved: defaults filled in, files resolved, "provenance" added
  const ExperimentType* type = nullptr;
  std::filesystem::path source;  ///< the experiment file; empty for the built-in default
  std::string stem;              ///< name for the default results folder
};

/** Reads the file (or the built-in default when `file` is empty), applies the
overrides, validates everything (host schema and plug-in schemas) and fills defaults.
Throws InputError listing every problem. **/
Experiment loadExperiment(const std::optional<std::filesystem::path>& file,
                          const std::vector<std::string>& overrides, const PluginHost& plugins);

/** Text of the built-in default experiment (models/experiments/default_evolution.json). **/
const char* defaultExperimentText();

/** Runs a loaded experiment into its results folder; returns the folder. **/
std::filesystem::path runExperiment(const Experiment& experiment, const PluginHost& plugins,
                                    const RunOptions& options, Progress& progress);

}  // namespace polywear
