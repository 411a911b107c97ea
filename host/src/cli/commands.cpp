#include "cli/commands.h"

#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include "cli/plugins_command.h"
#include "cli/report_command.h"
#include "core/paths.h"
#include "results/figure.h"
#include "workflows/experiment.h"
#include "workflows/sweep.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {

PluginHost loadPlugins(const GlobalOptions& g, bool warn) {
  PluginHost host(pluginSearchPath(g.plugin_path));
  if (warn)
    for (const PluginRefusal& r : host.refusals())
      std::cerr << "polywear: warning: refused " << r.file.string() << ": " << r.reason << "\n";
  return host;
}

/** The results folder of an MPI rank other than 0: a private temporary folder, removed
at the end. Empty on rank 0 and without MPI. **/
class ScratchResults {
 public:
  explicit ScratchResults(int rank) {
    if (rank == 0) return;
    path_ = fs::temp_directory_path() / ("polywear_rank" + std::to_string(rank) + "_" +
                                         std::to_string(static_cast<long long>(::getpid())));
  }
  ~ScratchResults() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string resultsFolderHelp() {
  return "Results folder:\n"
         "  A folder that holds an earlier polywear result (manifest.json, resolved.json or\n"
         "  summary.json) is refused with exit status 2 and nothing written, unless --resume\n"
         "  continues that run or --overwrite first removes the files it wrote (the ones\n"
         "  manifest.json lists; files of your own there are left alone). manifest.json is\n"
         "  kept up to date, atomically, as each file is written, so a killed run's files\n"
         "  are removed too. The folder is locked (.polywear.lock) while a run writes into\n"
         "  it: a second run on it exits with status 2 and names the first one's pid. The\n"
         "  lock ends with the process, so a killed run's folder can be resumed at once.\n";
}

std::string experimentTypeList() {
  std::string s = "Experiment types (\"METHOD §n\" is section n of docs/METHOD.md):\n";
  for (const ExperimentType& t : experimentTypes()) s += "  " + t.name + " — " + t.summary + "\n";
  return s;
}

}  // namespace

std::vector<Command> makeCommands(CLI::App& app, GlobalOptions& global) {
  std::vector<Command> commands;

  // run ---------------------------------------------------------------------------
  {
    struct State {
      std::string file;
      std::string out;
      RunOptions options;
    };
    auto s = std::make_shared<State>();
    CLI::App* run =
        app.add_subcommand("run", "run an experiment (the built-in default when no file is given)");
    run->add_option("experiment", s->file, "experiment JSON file")->type_name("EXPERIMENT.json");
    run->add_option("--out", s->out, "results folder (default results/<name>_<date-time>)")
        ->type_name("DIR");
    run->add_option("--set", s->options.overrides,
                    "override a value by its JSON path, e.g. evolution.iterations=3")
        ->type_name("KEY=VALUE");
    run->add_option("--jobs,-j", s->options.jobs, "parallel jobs")
        ->check(CLI::Range(1, 1024))
        ->type_name("N");
    CLI::Option* resume =
        run->add_flag("--resume", s->options.resume, "continue an interrupted run in --out DIR");
    run->add_flag("--overwrite", s->options.overwrite,
                  "remove the files an earlier run wrote in --out DIR (those its manifest.json "
                  "lists), then run")
        ->excludes(resume);
    run->footer(resultsFolderHelp() + "\n" + experimentTypeList());
    commands.push_back({run, [s, &global] {
                          // Under mpirun every rank runs the experiment; sweeps share their
                          // points (workflows/sweep.h) and only rank 0 writes the results.
                          const MpiScope mpi;
                          const ScratchResults scratch(MpiScope::rank());
                          s->options.quiet = global.quiet || !scratch.path().empty();
                          if (!s->out.empty()) s->options.out_dir = fs::path(s->out);
                          if (!scratch.path().empty()) {
                            s->options.out_dir = scratch.path();
                            s->options.resume = false;
                            s->options.overwrite = false;
                          }
                          const PluginHost host = loadPlugins(global, true);
                          std::optional<fs::path> file;
                          if (!s->file.empty()) file = fs::path(s->file);
                          const Experiment ex = loadExperiment(file, s->options.overrides, host);
                          Progress progress(global.quiet);
                          const fs::path out = runExperiment(ex, host, s->options, progress);
                          if (!scratch.path().empty()) return kExitOk;
                          std::cout << "results: " << out.string() << "\n";
                          std::error_code ec;
                          if (fs::exists(out / "figures", ec) && !fs::is_empty(out / "figures", ec))
                            std::cout << "figures: " << (out / "figures").string() << "\n";
                          if (fs::exists(out / "index.html", ec))
                            std::cout << "report: " << (out / "index.html").string() << "\n";
                          return kExitOk;
                        }});
  }

  // validate ------------------------------------------------------------------------
  {
    struct State {
      std::string file;
      std::vector<std::string> overrides;
      bool print = false;
    };
    auto s = std::make_shared<State>();
    CLI::App* v = app.add_subcommand("validate", "check an experiment file without running it");
    v->add_option("experiment", s->file, "experiment JSON file")
        ->required()
        ->type_name("EXPERIMENT.json");
    v->add_option("--set", s->overrides, "override a value by its JSON path")
        ->type_name("KEY=VALUE");
    v->add_flag("--print", s->print, "print the resolved configuration");
    commands.push_back({v, [s, &global] {
                          const PluginHost host = loadPlugins(global, true);
                          const Experiment ex =
                              loadExperiment(fs::path(s->file), s->overrides, host);
                          if (s->print)
                            std::cout << dumpJson(ex.config);
                          else
                            std::cout << s->file << ": valid " << ex.type->name << " experiment\n";
                          return kExitOk;
                        }});
  }

  // plugins --------------------------------------------------------------------------
  {
    struct State {
      bool json = false;
      bool check = false;
    };
    auto s = std::make_shared<State>();
    CLI::App* p = app.add_subcommand("plugins", "list the plug-ins found, with their parameters");
    p->add_flag("--json", s->json, "machine-readable output");
    p->add_flag("--check", s->check,
                "instantiate each plug-in with its defaults and make one call");
    commands.push_back({p, [s, &global] {
                          const PluginHost host = loadPlugins(global, false);
                          return runPluginsCommand(host, s->json, s->check);
                        }});
  }

  // contact --------------------------------------------------------------------------
  addContactCommand(app, global, commands);

  // report, compare -----------------------------------------------------------------
  addReportCommands(app, global, commands);

  // plot -----------------------------------------------------------------------------
  {
    auto dir = std::make_shared<std::string>();
    CLI::App* p = app.add_subcommand("plot", "redraw the figures of a results folder");
    p->add_option("results", *dir, "results folder")->required()->type_name("RESULTS_DIR");
    commands.push_back(
        {p, [dir] {
           const fs::path figures = fs::path(*dir) / "figures";
           std::error_code ec;
           if (!fs::is_directory(figures, ec))
             throw InputError("",
                              {{*dir, "no figures folder here; is it a polywear results folder?"}});
           const int failed = renderFigureScripts(figures);
           std::cout << "figures: " << figures.string() << "\n";
           return failed == 0 ? kExitOk : kExitRun;
         }});
  }

  return commands;
}

}  // namespace polywear
