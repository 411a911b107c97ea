#include "workflows/experiment.h"

#include <chrono>
#include <ctime>
#include <iostream>

#include "core/overrides.h"
#include "core/paths.h"
#include "core/schema.h"
#include "core/text.h"
#include "default_experiment.h"
#include "model/watchdog.h"
#include "polywear/version.h"
#include "results/report.h"

namespace polywear {
namespace fs = std::filesystem;

const char* defaultExperimentText() {
  return kDefaultExperimentJson;
}

namespace {

SchemaContext makeContext(const PluginHost& plugins, const fs::path& base) {
  SchemaContext ctx;
  if (!base.empty()) ctx.search_dirs.push_back(base);
  ctx.search_dirs.push_back(modelsDir());
  ctx.plugin_section = [&plugins](const std::string& kind, Json& section, const std::string& path,
                                  Diagnostics& diag, const SchemaContext& c) {
    plugins.validateSection(pluginKindFromName(kind), section, path, diag, c);
  };
  return ctx;
}

/** Every {plugin, params} section of a resolved configuration, with its path. **/
void collectPluginSections(const Json& v, const std::string& path, const PluginHost& plugins,
                           Json& out) {
  if (v.is_object()) {
    if (v.contains("plugin") && v["plugin"].is_string() && v.contains("params") && v.size() == 2) {
      for (const PluginInfo& p : plugins.plugins())
        if (p.name == v["plugin"].get<std::string>())
          out.push_back({{"path", path},
                         {"plugin", p.name},
                         {"kind", kindName(p.kind)},
                         {"version", p.version},
                         {"file", p.file.string()}});
      return;
    }
    for (const auto& [k, sub] : v.items()) collectPluginSections(sub, path + "/" + k, plugins, out);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      collectPluginSections(v[i], path + "/" + std::to_string(i), plugins, out);
  }
}

std::string timestamp(const char* format) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::localtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

}  // namespace

Experiment loadExperiment(const std::optional<fs::path>& file,
                          const std::vector<std::string>& overrides, const PluginHost& plugins) {
  Experiment ex;
  Json config;
  fs::path base;
  if (file) {
    config = readJsonFile(*file);
    std::error_code ec;
    ex.source = fs::weakly_canonical(*file, ec);
    base = ex.source.parent_path();
    ex.stem = file->stem().string();
  } else {
    config = parseJsonText(defaultExperimentText(), "built-in default experiment");
    base = modelsDir() / "experiments";
    ex.stem = "default_evolution";
  }
  if (!config.is_object())
    throw InputError(
        "", {{file ? file->string() : "default", "an experiment file must hold a JSON object"}});
  for (const std::string& o : overrides) applyOverride(config, o);
  // Provenance of an earlier run (resolved.json given back as input) is recomputed.
  config.erase("provenance");

  Diagnostics diag;
  if (!config.contains("type") || !config["type"].is_string()) {
    std::vector<std::string> names;
    for (const ExperimentType& t : experimentTypes()) names.push_back(t.name);
    diag.add("/type", "missing required key 'type' (string; one of: " + join(names, ", ") + ")");
    diag.throwIfAny();
  }
  const std::string type = config["type"].get<std::string>();
  for (const ExperimentType& t : experimentTypes())
    if (t.name == type) ex.type = &t;
  if (!ex.type) {
    std::vector<std::string> names;
    for (const ExperimentType& t : experimentTypes()) names.push_back(t.name);
    std::string msg = "unknown experiment type '" + type + "'";
    const std::string near = closestMatch(type, names);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    msg += "; available: " + join(names, ", ");
    diag.add("/type", msg);
    diag.throwIfAny();
  }
  const SchemaContext ctx = makeContext(plugins, base);
  validateSchema(ex.type->schema(), config, "", diag, ctx);
  if (diag.empty() && ex.type->check) ex.type->check(config, diag);
  diag.throwIfAny(file ? "invalid experiment " + file->string() + ":" : "invalid experiment:");

  Json used = Json::array();
  collectPluginSections(config, "", plugins, used);
  // Each plug-in checks what its schema cannot (file contents, min < max) when it is
  // made: make every one once now, so that such errors stop the run before anything is
  // written, and `validate` finds them too.
  for (const Json& u : used) {
    const std::string path = u["path"].get<std::string>();
    const Json& section = config.at(Json::json_pointer(path));
    try {
      const PluginKind kind = pluginKindFromName(u["kind"].get<std::string>());
      if (kind == PluginKind::Contact) plugins.createContact(section);
      if (kind == PluginKind::Wear) plugins.createWear(section);
      if (kind == PluginKind::Excitation) plugins.createExcitation(section);
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.items()) diag.add(path + "/params", d.where + ": " + d.message);
    }
  }
  diag.throwIfAny(file ? "invalid experiment " + file->string() + ":" : "invalid experiment:");
  config["provenance"] = {
      {"polywear_version", POLYWEAR_VERSION_STRING},
      {"plugin_abi_version", kAbiVersion},
      {"experiment_file", ex.source.empty() ? "(built-in default)" : ex.source.string()},
      {"overrides", overrides},
      {"plugins", used},
      {"resolved_at", timestamp("%Y-%m-%dT%H:%M:%S%z")}};
  ex.config = std::move(config);
  return ex;
}

fs::path runExperiment(const Experiment& ex, const PluginHost& plugins, const RunOptions& options,
                       Progress& progress) {
  fs::path out;
  if (options.out_dir) {
    out = *options.out_dir;
  } else {
    if (options.resume)
      throw InputError(
          "", {{"--resume", "needs --out DIR: the results folder of the run to continue"}});
    out = fs::path("results") / (ex.stem + "_" + timestamp("%Y%m%d-%H%M%S"));
  }
  if (options.resume) {
    std::error_code ec;
    if (!fs::exists(out / "resolved.json", ec))
      throw InputError("",
                       {{out.string(), "--resume: no resolved.json here; nothing to continue"}});
    // Resuming is only honest for the same experiment.
    Json before = readJsonFile(out / "resolved.json");
    Json now = ex.config;
    before.erase("provenance");
    now.erase("provenance");
    if (before != now) {
      std::string where;
      for (const auto& d : Json::diff(before, now)) {
        where = d.value("path", "");
        break;
      }
      throw InputError("", {{out.string(),
                             "--resume: the experiment differs from the one this folder holds "
                             "(first difference at " +
                                 where + ")"}});
    }
  }
  ResultsDir results(out, options.resume      ? ResultsDir::Earlier::Continue
                          : options.overwrite ? ResultsDir::Earlier::Overwrite
                                              : ResultsDir::Earlier::Refuse);
  if (!options.resume) results.writeJson("resolved.json", ex.config);
  const Json* timeout = nullptr;
  if (ex.config.contains("simulation") && ex.config["simulation"].contains("plugin_call_timeout_s"))
    timeout = &ex.config["simulation"]["plugin_call_timeout_s"];
  watchdog::configure(timeout ? timeout->get<double>() : 0.0, results.root().string());
  RunContext ctx{ex.config, plugins, results, options, progress};
  // run_status.json and index.html say how far the run got, also when it fails; the
  // report never fails the run.
  RunStatus status{"running", "", timestamp("%Y-%m-%dT%H:%M:%S%z"), -1};
  writeRunStatus(results, status);
  writeReportOrWarn(results);
  const auto wall0 = std::chrono::steady_clock::now();
  auto finish = [&](const std::string& state, const std::string& error) {
    status.status = state;
    status.error = error;
    status.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    try {
      writeRunStatus(results, status);
    } catch (const std::exception& e) {
      std::cerr << "polywear: warning: run_status.json was not written: " << e.what() << "\n";
    }
    writeReportOrWarn(results);
  };
  try {
    ex.type->run(ctx);
  } catch (const std::exception& e) {
    finish("failed", e.what());
    throw;
  }
  finish("done", "");
  return results.root();
}

}  // namespace polywear
