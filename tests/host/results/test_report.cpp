// The results report built from folders made here by hand (no simulation): what it says
// of a run's state, how it degrades for a folder of an unknown type or an older polywear,
// the configuration differences of `polywear compare`, and that nothing a run writes can
// break out of the page's markup. Regression guards of the page contract; the browser
// tests of tests/cli/test_report.cpp render real runs.
#include <gtest/gtest.h>

#include "results/report.h"
#include "results/report_page.h"
#include "support/report_dom.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

void writeJson(const fs::path& file, const Json& value) {
  test::writeFile(file, dumpJson(value));
}

Json evolutionSummary(const std::string& status, int done) {
  Json s = {
      {"type", "evolution"}, {"orders", {1, 2, 3}}, {"iterations_done", done}, {"status", status}};
  for (const char* w : {"left", "right"}) {
    Json a = Json::array(), l = Json::array();
    for (int i = 0; i <= done; ++i) {
      a.push_back({1.0, 0.5 + i, 0.25});
      l.push_back({0.0, 20 * std::log10(0.5 + i), 20 * std::log10(0.25)});
    }
    s[w] = {{"amplitude_um", a}, {"level_dB", l}};
  }
  return s;
}

std::string statusOf(const std::string& dom) {
  const std::vector<std::string> tags = test::tagsWith(dom, "data-status");
  return tags.empty() ? "" : test::attributeOf(tags.front(), "data-status");
}

TEST(Report, RunningEvolutionShowsItsLastFinishedIteration) {
  test::TempDir dir("report_running");
  writeJson(dir / "summary.json", evolutionSummary("running", 2));
  writeJson(dir / "run_status.json", {{"status", "running"}});
  const std::string html = buildReportHtml(dir.path());
  EXPECT_EQ(statusOf(html), "running");
  EXPECT_EQ(test::textAfter(html, "id=\"status\""), "running, last finished iteration 2");
}

TEST(Report, FailedRunShowsItsMessageEscaped) {
  test::TempDir dir("report_failed");
  writeJson(dir / "summary.json", {{"type", "growth_ratio"}});
  writeJson(dir / "run_status.json",
            {{"status", "failed"}, {"error", "plug-in 'x' failed: </script><b>bold</b>"}});
  const std::string html = buildReportHtml(dir.path());
  EXPECT_EQ(statusOf(html), "failed");
  EXPECT_EQ(test::textAfter(html, "id=\"status-message\""),
            "plug-in 'x' failed: </script><b>bold</b>");
  EXPECT_EQ(html.find("<b>bold"), std::string::npos);
}

TEST(Report, UnknownTypeGetsTheGenericPageWithAHeatMapOfItsMap) {
  test::TempDir dir("report_unknown");
  writeJson(dir / "resolved.json",
            {{"type", "tendency_scan"}, {"title", "A map </script> title"}, {"seed", 7}});
  writeJson(dir / "summary.json", {{"type", "tendency_scan"},
                                   {"dominant_order", 11},
                                   {"note", "from </script> a plug-in"},
                                   {"speeds_kmh", Json::array({60, 70, 80})},
                                   {"tendency", Json(std::vector<double>(50, 0.5))}});
  std::string csv = "speed_kmh,order,tendency\n";
  for (int v : {60, 70, 80})
    for (int n = 1; n <= 4; ++n)
      csv +=
          std::to_string(v) + "," + std::to_string(n) + "," + std::to_string(0.1 * (n - 2)) + "\n";
  test::writeFile(dir / "tendency_scan.csv", csv);
  test::writeFile(dir / "figures" / "map.png", "not looked at");
  const std::string html = buildReportHtml(dir.path());
  const std::string dom = test::stripScripts(html);

  EXPECT_NE(dom.find("no report section for the experiment type 'tendency_scan'"), std::string::npos);
  // Every scalar key and short list is shown with its path; the long list is not.
  std::vector<std::string> paths;
  for (const test::ShownValue& v : test::shownSummaryValues(dom)) {
    paths.push_back(v.path);
    EXPECT_EQ(test::compareWithSummary(readJsonFile(dir / "summary.json"), v), "") << v.path;
  }
  EXPECT_EQ(paths, (std::vector<std::string>{"/type", "/dominant_order", "/note", "/speeds_kmh"}));
  EXPECT_NE(dom.find("href=\"tendency_scan.csv\""), std::string::npos);
  EXPECT_NE(dom.find("<img src=\"figures/map.png\""), std::string::npos);
  const Json charts = test::chartSpecs(html);
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_EQ(charts[0]["kind"], "heatmap");
  EXPECT_EQ(charts[0]["x"]["values"], Json::array({"60", "70", "80"}));
  EXPECT_EQ(charts[0]["cells"].size(), 12u);
  EXPECT_DOUBLE_EQ(charts[0]["value_limit"].get<double>(), 0.2);
  // Text from the run never closes a script element or opens markup.
  EXPECT_EQ(html.find("A map </script>"), std::string::npos);
  EXPECT_EQ(html.find("from </script>"), std::string::npos);
}

TEST(Report, FolderOfAnOlderPolywearSaysWhatItCannotShow) {
  test::TempDir dir("report_old");
  Json summary = evolutionSummary("done", 1);
  summary.erase("status");  // older folders have neither a status nor run_status.json
  writeJson(dir / "summary.json", summary);
  const std::string dom = test::stripScripts(buildReportHtml(dir.path()));
  EXPECT_EQ(statusOf(dom), "unknown");
  EXPECT_NE(dom.find("summary.json has no circumference_m"), std::string::npos);
  EXPECT_NE(dom.find("The interactive polar plot of the OOR is not shown"), std::string::npos);
  EXPECT_NE(dom.find("There is no readable resolved.json"), std::string::npos);
}

TEST(Report, EmptyFolderSaysThereAreNoResultsYet) {
  test::TempDir dir("report_empty");
  const std::string dom = test::stripScripts(buildReportHtml(dir.path()));
  EXPECT_EQ(statusOf(dom), "unknown");
  EXPECT_EQ(test::textAfter(dom, "id=\"status\""), "no results yet");
}

TEST(Report, NumbersAreShownWithTheDigitsThatMatter) {
  using report::formatShort;
  EXPECT_EQ(formatShort(13.2376), "13.24");
  EXPECT_EQ(formatShort(-0.0355243), "-0.03552");
  EXPECT_EQ(formatShort(1.00001), "1.00001");  // a growth ratio is not 1
  EXPECT_EQ(formatShort(40), "40");
  EXPECT_EQ(formatShort(1e-5), "1e-05");
  EXPECT_EQ(formatShort(2.34567e-12), "2.346e-12");
  EXPECT_EQ(formatShort(NAN), "n/a");
}

TEST(Report, CsvTablesReadBackWithQuotedCells) {
  test::TempDir dir("report_csv");
  test::writeFile(dir / "t.csv", "a,label,b\n1,\"x, y\",2.5\n3,z,\n");
  const auto t = report::CsvData::read(dir / "t.csv", 1 << 20);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->rows(), 2u);
  EXPECT_EQ(t->text("label"), (std::vector<std::string>{"x, y", "z"}));
  EXPECT_DOUBLE_EQ(t->numbers("b")[0], 2.5);
  EXPECT_TRUE(std::isnan(t->numbers("b")[1]));
  std::string why;
  EXPECT_FALSE(report::CsvData::read(dir / "t.csv", 4, &why));
  EXPECT_NE(why.find("too large"), std::string::npos) << why;
}

TEST(Report, ConfigDifferencesLeaveProvenanceOutButNotThePluginBuilds) {
  auto resolved = [](const std::string& wear, const Json& params, const std::string& when) {
    return Json{
        {"type", "evolution"},
        {"speed_kmh", 70},
        {"wear", {{"plugin", wear}, {"params", params}}},
        {"excitations", Json::array({{{"plugin", "oor"}, {"params", {{"wheel", "both"}}}}})},
        {"provenance",
         {{"polywear_version", "0.1.0"},
          {"experiment_file", "/a/" + when + ".json"},
          {"overrides", Json::array({"wear.plugin=" + wear})},
          {"resolved_at", when},
          {"plugins", Json::array({{{"path", "/wear"},
                                    {"plugin", wear},
                                    {"version", wear == "kth" ? "1.0.0" : "1.1.0"},
                                    {"file", "/lib/" + wear + ".so"}},
                                   {{"path", "/excitations/0"},
                                    {"plugin", "oor"},
                                    {"version", "1.0.0"},
                                    {"file", "/lib/oor.so"}}})}}}};
  };
  const std::vector<ConfigDifference> d =
      findConfigDifferences({resolved("kth", {{"k", 1}, {"same", 2}}, "monday"),
                             resolved("usfd", {{"t", 3}, {"same", 2}}, "tuesday")});
  std::vector<std::string> keys;
  for (const ConfigDifference& x : d) keys.push_back(x.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"/wear/plugin", "/wear/params/k", "/wear/version",
                                            "/wear/file", "/wear/params/t"}));
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d[1].values, (std::vector<Json>{1, nullptr}));
  EXPECT_EQ(d[1].present, (std::vector<bool>{true, false}));
  EXPECT_EQ(d[4].values, (std::vector<Json>{nullptr, 3}));
  EXPECT_EQ(d[4].present, (std::vector<bool>{false, true}));
}

}  // namespace
}  // namespace polywear
