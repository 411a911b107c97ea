#include "results/report.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <map>
#include <set>

#include "core/errors.h"
#include "core/progress.h"
#include "core/text.h"
#include "polywear/version.h"
#include "results/report_page.h"
#include "results/report_sections.h"

namespace polywear {
namespace fs = std::filesystem;
using report::Cell;
using report::escapeHtml;
using report::KeyNumber;
using report::ReportFolder;
using report::ReportPage;

namespace {

std::string now(const char* format) {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

std::string stringAt(const Json& v, const std::string& pointer) {
  if (!v.is_object()) return "";
  const Json::json_pointer p(pointer);
  if (!v.contains(p)) return "";
  const Json& x = v.at(p);
  return x.is_string() ? x.get<std::string>() : x.is_null() ? "" : x.dump();
}

const Json* jsonAt(const Json& v, const std::string& pointer) {
  if (!v.is_object()) return nullptr;
  const Json::json_pointer p(pointer);
  return v.contains(p) ? &v.at(p) : nullptr;
}

/** What the page says of the run's state. **/
struct ShownStatus {
  std::string status;   ///< done, failed, running, unknown
  std::string text;     ///< the badge
  std::string message;  ///< the failure, or what is known
};

std::string failureFromSummary(const ReportFolder& f) {
  if (const Json* e = f.find("/error"); e && e->is_string()) return e->get<std::string>();
  if (const Json* c = f.find("/contact_loss"); c && c->is_object())
    return "contact loss of the " + c->value("wheel", std::string("?")) + " wheel" +
           (c->contains("iteration") ? " in iteration " + (*c)["iteration"].dump() : std::string());
  if (const Json* o = f.find("/oor_limit"); o && o->is_object())
    return "the OOR went beyond evolution.max_oor_peak_to_peak_um after iteration " +
           (o->contains("iteration") ? (*o)["iteration"].dump() : std::string("?"));
  return "";
}

ShownStatus findStatus(const ReportFolder& f) {
  const std::string rs = stringAt(f.run_status, "/status");
  const std::string ss = stringAt(f.summary, "/status");
  const Json* done = f.find("/iterations_done");
  const std::string iterations =
      done && done->is_number() ? ", last finished iteration " + done->dump() : std::string();
  if (rs == "failed" || ss == "failed") {
    std::string message = stringAt(f.run_status, "/error");
    if (message.empty()) message = failureFromSummary(f);
    return {"failed", "failed" + iterations, message.empty() ? "(no message recorded)" : message};
  }
  if (rs == "done" || ss == "done") return {"done", "done", ""};
  if (rs == "running" || ss == "running")
    return {"running",
            "running" + (iterations.empty() ? std::string(", nothing finished yet") : iterations),
            "The run had not ended when this page was written: it is still running, or it was "
            "stopped (killed, or ended by the watchdog) before it finished. What it finished is "
            "shown; `polywear report` rebuilds this page."};
  if (f.summary.is_object())
    return {"unknown", "status not recorded",
            "summary.json has no status and the folder no run_status.json (written by an older "
            "polywear): the run wrote its summary, but how it ended is not known."};
  return {"unknown", "no results yet",
          "There is no readable summary.json: the run has not written its results (still "
          "running, killed, or failed before)."};
}

std::string seedsText(const Json& v, const std::string& path, int depth = 0) {
  std::string out;
  if (depth > 6) return out;
  if (v.is_object()) {
    for (const auto& [k, sub] : v.items()) {
      if (k == "provenance") continue;
      if (k == "seed" && sub.is_number())
        out +=
            (out.empty() ? "" : ", ") + sub.dump() + (path.empty() ? "" : " (" + path + "/seed)");
      else if (const std::string s = seedsText(sub, path + "/" + k, depth + 1); !s.empty())
        out += (out.empty() ? "" : ", ") + s;
    }
  }
  return out;
}

void fact(std::string& html, const std::string& name, const std::string& value) {
  html += "<dt>" + escapeHtml(name) + "</dt><dd>" + escapeHtml(value) + "</dd>";
}

std::string wallTimeText(const ReportFolder& f) {
  if (const Json* w = f.find("/wall_time_s"); w && w->is_number())
    return formatDuration(w->get<double>());
  if (const Json* w = jsonAt(f.run_status, "/wall_time_s");
      w && w->is_number() && w->get<double>() >= 0)
    return formatDuration(w->get<double>());
  return "not recorded (the run has not finished, or an older polywear wrote the folder)";
}

void addRunSection(const ReportFolder& f, ReportPage& page) {
  page.beginSection("The run", "run");
  std::string dl = "<dl class=\"facts\">";
  fact(dl, "experiment type", f.type().empty() ? "unknown" : f.type());
  if (f.resolved.is_object()) {
    fact(dl, "experiment file", stringAt(f.resolved, "/provenance/experiment_file"));
    const Json* o = jsonAt(f.resolved, "/provenance/overrides");
    std::string overrides;
    if (o && o->is_array())
      for (const Json& s : *o)
        overrides += (overrides.empty() ? "--set " : " --set ") + s.get<std::string>();
    fact(dl, "overrides", overrides.empty() ? "none" : overrides);
    const std::string seeds = seedsText(f.resolved, "");
    fact(dl, "seed", seeds.empty() ? "none (nothing random)" : seeds);
    fact(dl, "polywear version",
         stringAt(f.resolved, "/provenance/polywear_version") + " (plug-in ABI " +
             stringAt(f.resolved, "/provenance/plugin_abi_version") + ")");
    fact(dl, "date (configuration resolved)", stringAt(f.resolved, "/provenance/resolved_at"));
  }
  if (const std::string end = stringAt(f.run_status, "/finished_at"); !end.empty())
    fact(dl, "ended", end);
  fact(dl, "wall time", wallTimeText(f));
  fact(dl, "results folder", f.dir.filename().string());
  page.html(dl + "</dl>");
  if (!f.resolved.is_object()) {
    page.note(
        "There is no readable resolved.json: the configuration, the plug-ins and the seed "
        "cannot be shown.");
    page.endSection();
    return;
  }
  const Json* plugins = jsonAt(f.resolved, "/provenance/plugins");
  if (plugins && plugins->is_array() && !plugins->empty()) {
    std::vector<std::vector<Cell>> rows;
    for (const Json& p : *plugins)
      rows.push_back({report::textCell(p.value("path", "")), report::textCell(p.value("kind", "")),
                      report::textCell(p.value("plugin", "")),
                      report::textCell(p.value("version", "")),
                      report::textCell(p.value("file", ""))});
    page.table({"section", "kind", "plug-in", "version", "file"}, rows, "Plug-ins");
  }
  page.heading("Resolved configuration");
  page.html(report::jsonTreeHtml(f.resolved,
                                 "resolved.json (every default filled in; it reruns as it is)"));
  page.endSection();
}

void addFilesSection(const ReportFolder& f, ReportPage& page) {
  page.beginSection("Files", "files");
  std::string list = "<ul class=\"files\">";
  for (const char* name : {"summary.json", "resolved.json", "run_status.json"}) {
    std::error_code ec;
    if (fs::exists(f.dir / name, ec))
      list += "<li><a href=\"" + std::string(name) + "\">" + name + "</a></li>";
  }
  for (const std::string& csv : f.csv_files) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(f.dir / csv, ec);
    std::string header;
    // Only the header line: the columns say what the table holds.
    if (FILE* in = std::fopen((f.dir / csv).c_str(), "r")) {
      char buf[2048];
      if (std::fgets(buf, sizeof buf, in)) header = buf;
      std::fclose(in);
      while (!header.empty() && (header.back() == '\n' || header.back() == '\r')) header.pop_back();
    }
    list += "<li data-csv><a href=\"" + escapeHtml(csv) + "\">" + escapeHtml(csv) + "</a> (" +
            (ec ? std::string("?") : report::formatShort(static_cast<double>(size) / 1024.0, 3)) +
            " KiB) <span class=\"cols\">" + escapeHtml(header) + "</span></li>";
  }
  list += "</ul>";
  if (f.csv_files.empty()) page.note("This folder has no CSV tables.");
  page.html(list);
  std::error_code ec;
  if (fs::is_directory(f.dir / "figures", ec))
    page.html(
        "<p>Figures, each with its gnuplot script and data: <a href=\"figures/\">figures/</a>. "
        "<code>polywear plot</code> redraws them.</p>");
  page.endSection();
}

std::string footerHtml() {
  return "Written by polywear " POLYWEAR_VERSION_STRING " at " +
         escapeHtml(now("%Y-%m-%d %H:%M:%S")) +
         ". The page works offline and needs nothing but the folder it is in (zip the folder to "
         "send it); <code>polywear report DIR</code> rebuilds it. Interactive charts: Apache "
         "ECharts 5.6.0 (Apache License 2.0), embedded.";
}

void keyNumbersTable(const std::vector<KeyNumber>& k, ReportPage& page) {
  std::vector<std::vector<Cell>> rows;
  for (const KeyNumber& n : k) rows.push_back({report::textCell(n.label), n.cell});
  // A long list reads better in two columns than as one tall table.
  if (rows.size() <= 8) {
    page.table({"quantity", "value"}, rows, "From summary.json");
    return;
  }
  const std::size_t half = (rows.size() + 1) / 2;
  page.html("<div class=\"key-columns\">");
  page.table({"quantity", "value"}, {rows.begin(), rows.begin() + static_cast<long>(half)},
             "From summary.json");
  page.table({"quantity", "value"}, {rows.begin() + static_cast<long>(half), rows.end()},
             "(continued)");
  page.html("</div>");
}

}  // namespace

void writeRunStatus(const ResultsDir& dir, const RunStatus& s) {
  Json j = {{"status", s.status},
            {"error", s.error.empty() ? Json(nullptr) : Json(s.error)},
            {"started_at", s.started_at},
            {"finished_at", s.wall_time_s >= 0 ? Json(now("%Y-%m-%dT%H:%M:%S%z")) : Json(nullptr)},
            {"wall_time_s", s.wall_time_s >= 0 ? Json(s.wall_time_s) : Json(nullptr)},
            {"polywear_version", POLYWEAR_VERSION_STRING}};
  dir.writeJson("run_status.json", j);
}

std::string buildReportHtml(const fs::path& dir) {
  const ReportFolder f = report::readFolder(dir);
  const std::string type = f.type();
  std::string title = stringAt(f.resolved, "/title");
  if (title.empty())
    title = (type.empty() ? std::string("polywear") : type) + " run " + dir.filename().string();
  ReportPage page(title, "polywear results" + (type.empty() ? std::string() : ": " + type));

  const ShownStatus st = findStatus(f);
  std::string header;
  if (const std::string d = stringAt(f.resolved, "/description"); !d.empty())
    header += "<p class=\"description\">" + escapeHtml(d) + "</p>";
  header += "<div>Status: <span id=\"status\" class=\"status " + st.status + "\" data-status=\"" +
            st.status + "\">" + escapeHtml(st.text) + "</span></div>";
  if (!st.message.empty())
    header +=
        "<div class=\"status-message\" id=\"status-message\">" + escapeHtml(st.message) + "</div>";
  page.addHeader(header);
  report::addRunWarnings(f, page);

  const report::TypeReport* t = report::findTypeReport(type);
  report::SectionContext ctx{f, page, {}};
  page.beginSection("Key numbers", "key-numbers");
  if (!f.summary.is_object()) {
    page.note("There is no readable summary.json yet: no key numbers to show.");
  } else if (t) {
    keyNumbersTable(t->key_numbers(f), page);
  } else {
    page.note("This polywear has no report section for the experiment type '" + type +
              "': shown are the keys of summary.json, every figure and every table, without the "
              "interactive figures of the type.");
    keyNumbersTable(report::genericKeyNumbers(f), page);
  }
  page.endSection();
  if (t && f.summary.is_object()) t->section(ctx);
  report::genericSection(ctx);
  addFilesSection(f, page);
  addRunSection(f, page);
  return page.render(footerHtml());
}

void writeReport(const ResultsDir& dir) {
  dir.writeText("index.html", buildReportHtml(dir.root()));
}

bool writeReportOrWarn(const ResultsDir& dir) noexcept {
  try {
    writeReport(dir);
    return true;
  } catch (const std::exception& e) {
    std::cerr << "polywear: warning: the report (index.html) was not written: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "polywear: warning: the report (index.html) was not written\n";
  }
  return false;
}

// --- comparison ------------------------------------------------------------------------

namespace {

/** A key as a JSON pointer token (RFC 6901: "~" as "~0", "/" as "~1"). **/
std::string escapePointerToken(const std::string& key) {
  std::string out;
  for (char c : key)
    out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

void flattenConfig(const Json& v, const std::string& path,
                   std::vector<std::pair<std::string, Json>>& out) {
  if (v.is_object() && !v.empty()) {
    for (const auto& [k, sub] : v.items()) {
      if (path.empty() && k == "provenance") continue;
      flattenConfig(sub, path + "/" + escapePointerToken(k), out);
    }
  } else if (v.is_array() && !v.empty()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      flattenConfig(v[i], path + "/" + std::to_string(i), out);
  } else {
    out.push_back({path, v});
  }
}

std::string valueText(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

std::vector<ConfigDifference> findConfigDifferences(const std::vector<Json>& resolved) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  std::vector<std::map<std::string, Json>> maps;
  for (const Json& r : resolved) {
    std::vector<std::pair<std::string, Json>> flat;
    if (r.is_object()) flattenConfig(r, "", flat);
    // What the configuration cannot say of itself: which plug-in build ran, and which
    // polywear. The rest of the provenance (date, experiment file, the --set that made
    // the configuration) differs between any two runs or is already in the values.
    if (const Json* plugins = jsonAt(r, "/provenance/plugins"); plugins && plugins->is_array())
      for (const Json& p : *plugins) {
        const std::string at = p.value("path", "");
        flat.push_back({at + "/version", p.value("version", Json())});
        flat.push_back({at + "/file", p.value("file", Json())});
      }
    if (const Json* v = jsonAt(r, "/provenance/polywear_version"))
      flat.push_back({"/provenance/polywear_version", *v});
    std::map<std::string, Json> m;
    for (auto& [k, v] : flat) {
      if (seen.insert(k).second) keys.push_back(k);
      m[k] = v;
    }
    maps.push_back(std::move(m));
  }
  std::vector<ConfigDifference> out;
  for (const std::string& k : keys) {
    ConfigDifference d{k, {}, {}};
    bool differ = false;
    for (const auto& m : maps) {
      const auto it = m.find(k);
      d.values.push_back(it == m.end() ? Json(nullptr) : it->second);
      d.present.push_back(it != m.end());
      differ = differ || d.values.back() != d.values.front() || it == m.end();
    }
    if (differ) out.push_back(std::move(d));
  }
  return out;
}

std::string buildComparisonHtml(const std::vector<fs::path>& dirs, const fs::path& out) {
  Diagnostics diag;
  std::vector<ReportFolder> folders;
  for (const fs::path& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) {
      diag.add(d.string(), "not a folder");
      continue;
    }
    ReportFolder f = report::readFolder(fs::weakly_canonical(d, ec));
    if (!f.resolved.is_object() && !f.summary.is_object())
      diag.add(d.string(),
               "no resolved.json or summary.json here; is it a polywear results folder?");
    folders.push_back(std::move(f));
  }
  diag.throwIfAny("cannot compare:");
  std::set<std::string> types;
  for (const ReportFolder& f : folders) types.insert(f.type());
  if (types.size() > 1) {
    for (std::size_t i = 0; i < folders.size(); ++i)
      diag.add(dirs[i].string(), "type '" + folders[i].type() + "'");
    diag.throwIfAny("cannot compare runs of different experiment types:");
  }
  const std::string type = folders.front().type();
  std::vector<report::ComparedRun> runs;
  for (std::size_t i = 0; i < folders.size(); ++i) {
    std::string label(1, static_cast<char>('A' + static_cast<int>(i % 26)));
    if (i >= 26) label += std::to_string(i / 26);
    runs.push_back({&folders[i], label});
  }

  ReportPage page("Comparison of " + std::to_string(folders.size()) + " " + type + " runs",
                  "polywear comparison: " + type);
  page.addHeader(
      "<p class=\"description\">Runs side by side: the configuration keys that "
      "differ, the key numbers of each run, and their figures overlaid. Each run's own "
      "report is linked below.</p>");

  page.beginSection("The runs", "runs");
  std::string t =
      "<table id=\"runs\"><thead><tr><th>run</th><th>folder</th><th>title</th>"
      "<th>status</th><th>date</th><th>wall time</th></tr></thead><tbody>";
  std::error_code ec;
  const fs::path out_dir = fs::weakly_canonical(out, ec);
  for (const report::ComparedRun& r : runs) {
    const ReportFolder& f = *r.folder;
    const ShownStatus st = findStatus(f);
    // Relative links keep working when the runs and the comparison are moved together.
    const fs::path rel = f.dir.lexically_relative(out_dir);
    const std::string href = (rel.empty() ? f.dir : rel).string() + "/index.html";
    t += "<tr data-run=\"" + escapeHtml(r.label) + "\"><td>" + escapeHtml(r.label) +
         "</td><td><a href=\"" + escapeHtml(href) + "\">" + escapeHtml(f.dir.filename().string()) +
         "</a></td><td>" + escapeHtml(stringAt(f.resolved, "/title")) +
         "</td><td><span class=\"status " + st.status + "\" data-status=\"" + st.status + "\">" +
         escapeHtml(st.text) + "</span></td><td>" +
         escapeHtml(stringAt(f.resolved, "/provenance/resolved_at")) + "</td><td>" +
         escapeHtml(wallTimeText(f)) + "</td></tr>";
  }
  page.html(t + "</tbody></table>");
  page.endSection();

  page.beginSection("Configuration differences", "differences");
  std::vector<Json> resolved;
  for (const ReportFolder& f : folders) resolved.push_back(f.resolved);
  const std::vector<ConfigDifference> diffs = findConfigDifferences(resolved);
  if (diffs.empty()) {
    page.paragraph("The resolved configurations are the same (provenance aside).");
  } else {
    std::string d_html =
        "<table id=\"config-differences\"><caption>Keys of resolved.json whose values "
        "differ (a plug-in's version and file are listed under its section)</caption>"
        "<thead><tr><th>key</th>";
    for (const report::ComparedRun& r : runs) d_html += "<th>" + escapeHtml(r.label) + "</th>";
    d_html += "</tr></thead><tbody>";
    for (const ConfigDifference& d : diffs) {
      d_html += "<tr data-config-key=\"" + escapeHtml(d.key) + "\"><td><code>" + escapeHtml(d.key) +
                "</code></td>";
      for (std::size_t i = 0; i < d.values.size(); ++i)
        d_html += "<td>" + escapeHtml(d.present[i] ? valueText(d.values[i]) : "(absent)") + "</td>";
      d_html += "</tr>";
    }
    page.html(d_html + "</tbody></table>");
  }
  page.endSection();

  page.beginSection("Key numbers", "key-numbers");
  const report::TypeReport* tr = report::findTypeReport(type);
  std::vector<std::string> labels;
  std::vector<std::map<std::string, Cell>> cells(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::vector<KeyNumber> k =
        tr ? tr->key_numbers(*runs[i].folder) : report::genericKeyNumbers(*runs[i].folder);
    for (const KeyNumber& n : k) {
      if (std::find(labels.begin(), labels.end(), n.label) == labels.end())
        labels.push_back(n.label);
      Cell c = n.cell;
      c.run = runs[i].label;
      cells[i][n.label] = c;
    }
  }
  std::vector<std::vector<Cell>> table;
  for (const std::string& l : labels) {
    std::vector<Cell> row = {report::textCell(l)};
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const auto it = cells[i].find(l);
      row.push_back(it == cells[i].end() ? report::textCell("—") : it->second);
    }
    table.push_back(row);
  }
  std::vector<std::string> header = {"quantity"};
  for (const report::ComparedRun& r : runs) header.push_back(r.label);
  page.table(header, table, "From each run's summary.json");
  page.endSection();

  if (tr && tr->overlay) {
    tr->overlay(runs, page);
  } else {
    page.beginSection("Figures", "overlay");
    page.note("This polywear overlays no figures for the type '" + type +
              "'; each run's own report has its figures.");
    page.endSection();
  }
  return page.render(footerHtml());
}

}  // namespace polywear
