// The results report (index.html) of real runs, rendered in headless Chromium: an
// evolution, a wear_frf sweep, a failed run and a `polywear compare` page. From the page
// itself (the DOM after its script ran, not only a screenshot): every chart was drawn and
// every figure loaded, the status and every number shown from summary.json match the
// file, and no request left the machine (the page's own list of loaded resources and the
// browser's network log). Then, without a browser: a run killed after an iteration shows
// "running, last finished iteration k" and `polywear report` rebuilds a page
// (test_report_types.cpp: every experiment type writes its page). Regression guards of
// the report contract.
//
// Chromium comes from setup.sh (Debian package `chromium`); without it the browser tests
// skip and say so.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <thread>

#include "core/json_io.h"
#include "support/report_dom.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

std::string experiment(const std::string& name) {
  return (test::modelsDir() / "experiments" / name).string();
}

fs::path findChromium() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t at = 0; at <= dirs.size();) {
    std::size_t end = dirs.find(':', at);
    if (end == std::string::npos) end = dirs.size();
    const fs::path p = fs::path(dirs.substr(at, end - at)) / "chromium";
    std::error_code ec;
    if (fs::exists(p, ec)) return p;
    at = end + 1;
  }
  return {};
}

#define REQUIRE_CHROMIUM()                                                               \
  if (findChromium().empty())                                                            \
  GTEST_SKIP() << "chromium is not installed (setup.sh installs it): the report is not " \
                  "rendered in a browser"

/** What the browser made of a page. **/
struct Rendered {
  std::string dom;                         ///< the DOM after the script ran, scripts' text left out
  Json check;                              ///< the page's own record (data-report-check)
  std::string state;                       ///< data-report-state
  std::vector<std::string> page_requests;  ///< requests of the page to anything but files
  std::vector<std::string> browser_requests;  ///< Chromium's own background requests
};

/** Renders a page in headless Chromium and reads back the DOM and the network log. Any
host name resolves to nothing (--host-resolver-rules), so even a request that was tried
cannot leave the machine; the log shows whether one was. **/
Rendered render(const fs::path& page) {
  test::TempDir profile("chromium_profile");
  const fs::path netlog = profile / "netlog.json";
  const test::CommandResult r = test::runProgram(
      {findChromium().string(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
       "--no-first-run", "--disable-background-networking", "--disable-component-update",
       "--disable-sync", "--disable-features=NetworkTimeServiceQuerying",
       "--host-resolver-rules=MAP * ~NOTFOUND", "--user-data-dir=" + (profile / "user").string(),
       "--log-net-log=" + netlog.string(), "--window-size=1280,2000", "--virtual-time-budget=15000",
       "--dump-dom", "file://" + fs::weakly_canonical(page).string()});
  Rendered out;
  EXPECT_EQ(r.exit_status, 0) << r.err;
  out.dom = test::stripScripts(r.out);
  const std::vector<std::string> html = test::tagsWith(out.dom, "data-report-check");
  if (!html.empty()) {
    out.check = Json::parse(test::attributeOf(html.front(), "data-report-check"));
    out.state = test::attributeOf(html.front(), "data-report-state");
  }
  // The network log: every URL request the browser started.
  Json log;
  try {
    log = readJsonFile(netlog);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "the network log did not parse: " << e.what();
    return out;
  }
  const int start_job = log["constants"]["logEventTypes"].value("URL_REQUEST_START_JOB", -1);
  for (const Json& e : log["events"]) {
    if (e.value("type", -2) != start_job || !e.contains("params")) continue;
    const Json& p = e["params"];
    const std::string url = p.value("url", "");
    if (url.empty()) continue;  // a job without a URL of its own (a redirect, a retry)
    if (url.rfind("file:", 0) == 0 || url.rfind("data:", 0) == 0 || url.rfind("blob:", 0) == 0)
      continue;
    // Chromium's own requests (update check, account list) have no initiator and are
    // not keyed to the page's site; a request of the page is keyed to file://.
    const bool browser = p.value("initiator", "") == "not an origin" &&
                         p.value("network_isolation_key", "").find("file://") == std::string::npos;
    (browser ? out.browser_requests : out.page_requests).push_back(url);
  }
  return out;
}

/** The checks every rendered report must pass, against its own summary.json. **/
void expectRenderedPage(const Rendered& r, const std::map<std::string, Json>& summaries,
                        std::size_t min_charts, std::size_t min_values) {
  ASSERT_EQ(r.state, "complete") << "the page's script did not report back: " << r.check.dump();
  // Every chart drawn: as many as the page has chart elements, each marked by its chart.
  const std::size_t chart_divs = test::tagsWith(r.dom, "data-chart").size();
  EXPECT_GE(chart_divs, min_charts);
  EXPECT_EQ(r.check["charts"], chart_divs);
  EXPECT_EQ(r.check["charts_ok"], chart_divs) << r.check.dump();
  for (const std::string& tag : test::tagsWith(r.dom, "data-chart"))
    EXPECT_EQ(test::attributeOf(tag, "data-rendered"), "ok") << tag;
  // Every <img> loaded, with a width.
  std::size_t images = 0;
  for (std::size_t at = r.dom.find("<img "); at != std::string::npos;
       at = r.dom.find("<img ", at + 1)) {
    const std::string tag = r.dom.substr(at + 1, r.dom.find('>', at) - at - 1);
    ++images;
    EXPECT_EQ(test::attributeOf(tag, "data-loaded"), "true") << tag;
    EXPECT_GT(std::atoi(test::attributeOf(tag, "data-natural-width").c_str()), 0) << tag;
  }
  EXPECT_EQ(r.check["images"], images);
  EXPECT_EQ(r.check["images_ok"], images) << r.check.dump();
  EXPECT_TRUE(r.check["errors"].empty()) << r.check.dump();
  EXPECT_TRUE(r.check["blocked"].empty()) << r.check.dump();
  // Nothing but files beside the page and inline data.
  for (const Json& u : r.check["resources"]) {
    const std::string url = u.get<std::string>();
    EXPECT_TRUE(url.rfind("file:", 0) == 0 || url.rfind("data:", 0) == 0) << url;
  }
  EXPECT_TRUE(r.page_requests.empty()) << "the page requested " << r.page_requests.front();
  if (!r.browser_requests.empty())
    std::printf("chromium's own background requests (resolved to nothing): %zu\n",
                r.browser_requests.size());
  // The numbers shown are summary.json's.
  const std::vector<test::ShownValue> shown = test::shownSummaryValues(r.dom);
  EXPECT_GE(shown.size(), min_values);
  for (const test::ShownValue& v : shown) {
    const auto s = summaries.find(v.run);
    ASSERT_NE(s, summaries.end()) << "a value of an unknown run '" << v.run << "'";
    EXPECT_EQ(test::compareWithSummary(s->second, v), "") << "run '" << v.run << "'";
  }
}

/** The status the page shows and the status of the run's files. **/
void expectStatus(const Rendered& r, const fs::path& dir, const std::string& want) {
  const std::vector<std::string> tags = test::tagsWith(r.dom, "data-status");
  ASSERT_FALSE(tags.empty());
  EXPECT_EQ(test::attributeOf(tags.front(), "data-status"), want);
  const Json summary = readJsonFile(dir / "summary.json");
  if (summary.contains("status")) {
    EXPECT_EQ(summary["status"], want);
  }
  EXPECT_EQ(readJsonFile(dir / "run_status.json")["status"], want);
}

class ReportPages : public ::testing::Test {
 protected:
  test::TempDir dir{"report"};
  fs::path run(const std::string& name, std::vector<std::string> args, int expect = 0) {
    args.insert(args.begin(), "run");
    for (const std::string& a :
         {std::string("--out"), (dir / name).string(), std::string("--quiet")})
      args.push_back(a);
    const test::CommandResult r = test::runPolywear(args);
    EXPECT_EQ(r.exit_status, expect) << r.err;
    EXPECT_TRUE(fs::exists(dir / name / "index.html")) << name;
    return dir / name;
  }
};

const std::vector<std::string> kShortEvolution = {"--set", "evolution.iterations=2", "--set",
                                                  "evolution.revolutions=2"};

TEST_F(ReportPages, EvolutionRendersWithItsLevelsPolarAndOrders) {
  REQUIRE_CHROMIUM();
  const fs::path out = run("evolution", kShortEvolution);
  const Rendered r = render(out / "index.html");
  expectRenderedPage(r, {{"", readJsonFile(out / "summary.json")}}, 4, 30);
  expectStatus(r, out, "done");
  // One check box per iteration (0, 1, 2) drives both level charts.
  const std::vector<std::string> toggles = test::tagsWith(r.dom, "data-toggle-group");
  ASSERT_EQ(toggles.size(), 1u);
  EXPECT_EQ(test::attributeOf(toggles.front(), "data-toggle-group"), "iterations");
  std::size_t boxes = 0;
  for (std::size_t at = r.dom.find("type=\"checkbox\""); at != std::string::npos;
       at = r.dom.find("type=\"checkbox\"", at + 1))
    ++boxes;
  EXPECT_EQ(boxes, 3u);
  for (const char* id :
       {"id=\"levels\"", "id=\"polar\"", "id=\"orders\"", "id=\"run\"", "id=\"files\""})
    EXPECT_NE(r.dom.find(id), std::string::npos) << id;
  for (const char* csv : {"oor_orders.csv", "oor_vs_angle.csv", "wear_vs_angle.csv"})
    EXPECT_NE(r.dom.find(std::string("href=\"") + csv + "\""), std::string::npos) << csv;
}

TEST_F(ReportPages, WearFrfRendersItsFrfTendencyAndOrdersPerSpeed) {
  REQUIRE_CHROMIUM();
  const fs::path out =
      run("frf", {experiment("wear_frf_oor.json"), "--set", "wear_frf.frequency_min_Hz=40", "--set",
                  "wear_frf.frequency_max_Hz=80", "--set", "wear_frf.frequency_step_Hz=20", "--set",
                  "wear_frf.revolutions=1", "--set", "wear_frf.settling_s=0.3"});
  const Rendered r = render(out / "index.html");
  expectRenderedPage(r, {{"", readJsonFile(out / "summary.json")}}, 3, 10);
  expectStatus(r, out, "done");
  for (const char* path :
       {"/boundary_frequencies_Hz", "/speeds/0/growing_orders", "/speeds/1/dominant_order"})
    EXPECT_NE(r.dom.find(std::string("data-summary-path=\"") + path + "\""), std::string::npos)
        << path;
}

TEST_F(ReportPages, FailedRunShowsItsMessageAndWarning) {
  REQUIRE_CHROMIUM();
  // The first update grows a millimetre polygon: the OOR limit stops the run (exit 3).
  const fs::path out =
      run("failed",
          {"--set", "evolution.amplification=3e9", "--set", "evolution.revolutions=2", "--set",
           "evolution.points_per_revolution=1024"},
          3);
  const Rendered r = render(out / "index.html");
  expectRenderedPage(r, {{"", readJsonFile(out / "summary.json")}}, 4, 10);
  expectStatus(r, out, "failed");
  const std::string message = test::textAfter(r.dom, "id=\"status-message\"");
  EXPECT_NE(message.find("beyond evolution.max_oor_peak_to_peak_um"), std::string::npos) << message;
  EXPECT_EQ(message, readJsonFile(out / "run_status.json")["error"].get<std::string>());
  EXPECT_NE(test::textAfter(r.dom, "data-warning").find("OOR limit: after iteration 1"),
            std::string::npos);
}

/** The leaves of a JSON value by JSON pointer. **/
void leaves(const Json& v, const std::string& path, std::map<std::string, Json>& out) {
  if (v.is_object() && !v.empty()) {
    for (const auto& [k, sub] : v.items()) leaves(sub, path + "/" + k, out);
  } else if (v.is_array() && !v.empty()) {
    for (std::size_t i = 0; i < v.size(); ++i) leaves(v[i], path + "/" + std::to_string(i), out);
  } else {
    out[path] = v;
  }
}

TEST_F(ReportPages, CompareOfTwoWearModelsDiffersExactlyInTheWearSection) {
  REQUIRE_CHROMIUM();
  const fs::path a = run("kth", kShortEvolution);
  std::vector<std::string> usfd = kShortEvolution;
  usfd.insert(usfd.end(), {"--set", "wear.plugin=usfd"});
  const fs::path b = run("usfd", usfd);
  const test::CommandResult c =
      test::runPolywear({"compare", a.string(), b.string(), "--out", (dir / "cmp").string()});
  ASSERT_EQ(c.exit_status, 0) << c.err;
  const Rendered r = render(dir / "cmp" / "index.html");
  expectRenderedPage(
      r, {{"A", readJsonFile(a / "summary.json")}, {"B", readJsonFile(b / "summary.json")}}, 4, 20);

  // The keys the page lists as different...
  std::set<std::string> shown;
  for (const std::string& tag : test::tagsWith(r.dom, "data-config-key"))
    shown.insert(test::attributeOf(tag, "data-config-key"));
  // ...are the leaves of the wear section that differ, and the wear plug-in's version and
  // file: the two runs differ in nothing else.
  const Json ra = readJsonFile(a / "resolved.json"), rb = readJsonFile(b / "resolved.json");
  std::map<std::string, Json> la, lb;
  leaves(ra["wear"], "/wear", la);
  leaves(rb["wear"], "/wear", lb);
  std::set<std::string> expected;
  for (const auto* m : {&la, &lb})
    for (const auto& [k, v] : *m)
      if (!la.count(k) || !lb.count(k) || la[k] != lb[k]) expected.insert(k);
  auto wearPlugin = [](const Json& resolved) {
    for (const Json& p : resolved["provenance"]["plugins"])
      if (p["path"] == "/wear") return p;
    return Json();
  };
  for (const char* k : {"version", "file"})
    if (wearPlugin(ra)[k] != wearPlugin(rb)[k]) expected.insert(std::string("/wear/") + k);
  EXPECT_TRUE(expected.count("/wear/plugin"));
  EXPECT_TRUE(expected.count("/wear/file"));
  EXPECT_EQ(shown, expected);
  for (const std::string& k : shown) EXPECT_EQ(k.rfind("/wear/", 0), 0u) << k;
  // Each run links its own report.
  EXPECT_NE(r.dom.find("href=\"../kth/index.html\""), std::string::npos);
  EXPECT_NE(r.dom.find("href=\"../usfd/index.html\""), std::string::npos);
}

TEST_F(ReportPages, CompareRefusesRunsOfDifferentTypes) {
  const fs::path a =
      run("evo", {"--set", "evolution.iterations=1", "--set", "evolution.revolutions=1"});
  test::writeFile(
      dir / "gr.json",
      R"({"type": "growth_ratio", "growth_ratio": {"ratio_points": 5, "phase_points": 13}})");
  const fs::path b = run("gr", {(dir / "gr.json").string()});
  const test::CommandResult c =
      test::runPolywear({"compare", a.string(), b.string(), "--out", (dir / "cmp").string()});
  EXPECT_EQ(c.exit_status, 2);
  EXPECT_NE(c.err.find("cannot compare runs of different experiment types"), std::string::npos)
      << c.err;
  EXPECT_FALSE(fs::exists(dir / "cmp"));
}

TEST_F(ReportPages, KilledEvolutionShowsRunningWithItsLastFinishedIteration) {
  const fs::path out = dir / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(POLYWEAR_EXECUTABLE, POLYWEAR_EXECUTABLE, "run", "--out", out.c_str(), "--quiet",
            "--set", "evolution.iterations=4", "--set", "evolution.revolutions=2",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it (SIGKILL) once its page says an iteration is finished.
  bool seen = false;
  for (int i = 0; i < 6000 && !seen; ++i) {
    std::error_code ec;
    seen =
        fs::exists(out / "index.html", ec) &&
        test::readFile(out / "index.html").find("last finished iteration 1") != std::string::npos;
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(seen) << "the page never showed a finished iteration";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  const Json summary = readJsonFile(out / "summary.json");
  const std::string want = "running, last finished iteration " + summary["iterations_done"].dump();
  for (int pass = 0; pass < 2; ++pass) {
    const std::string dom = test::stripScripts(test::readFile(out / "index.html"));
    EXPECT_EQ(test::textAfter(dom, "id=\"status\""), want) << "pass " << pass;
    // `polywear report` rebuilds the same state from the folder.
    fs::remove(out / "index.html");
    const test::CommandResult r = test::runPolywear({"report", out.string()});
    ASSERT_EQ(r.exit_status, 0) << r.err;
  }
}

}  // namespace
}  // namespace polywear
