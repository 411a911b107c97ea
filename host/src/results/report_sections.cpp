#include "results/report_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/text.h"

namespace polywear::report {
namespace {

const char* const kWheels[2] = {"left", "right"};

// --- reading the summary ---------------------------------------------------------------

std::vector<double> numbersAt(const ReportFolder& f, const std::string& pointer) {
  std::vector<double> out;
  const Json* v = f.find(pointer);
  if (!v || !v->is_array()) return out;
  for (const Json& e : *v) out.push_back(e.is_number() ? e.get<double>() : NAN);
  return out;
}

double numberAt(const ReportFolder& f, const std::string& pointer) {
  const Json* v = f.find(pointer);
  return v && v->is_number() ? v->get<double>() : NAN;
}

double resolvedNumber(const ReportFolder& f, const std::string& pointer) {
  if (!f.resolved.is_object()) return NAN;
  const Json::json_pointer p(pointer);
  return f.resolved.contains(p) && f.resolved.at(p).is_number() ? f.resolved.at(p).get<double>()
                                                                : NAN;
}

/** A change in dB, to the hundredth: finer is below what the levels mean. **/
Cell decibelChange(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f", v);
  Cell c = numberCell(v);
  c.text = std::isfinite(v) ? buf : "n/a";
  return c;
}

std::string str(int i) {
  return std::to_string(i);
}
std::string str(std::size_t i) {
  return std::to_string(i);
}

/** "3–7, 9, 12–13" **/
std::string orderRanges(const std::vector<int>& orders) {
  std::string s;
  for (std::size_t i = 0; i < orders.size();) {
    std::size_t j = i;
    while (j + 1 < orders.size() && orders[j + 1] == orders[j] + 1) ++j;
    if (!s.empty()) s += ", ";
    s += std::to_string(orders[i]);
    if (j > i) s += "–" + std::to_string(orders[j]);
    i = j + 1;
  }
  return s.empty() ? "none" : s;
}

// --- chart specifications (drawn by report.js) -------------------------------------------

Json axis(const std::string& label, bool log = false) {
  Json a = {{"label", label}};
  if (log) a["log"] = true;
  return a;
}

Json finiteOrNull(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json series(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
            const std::string& style = "linepoints") {
  Json points = Json::array();
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    points.push_back(Json::array({finiteOrNull(x[i]), finiteOrNull(y[i])}));
  return {{"name", name}, {"points", points}, {"style", style}};
}

Json linesSpec(const std::string& title, const Json& x, const Json& y, const Json& all_series) {
  return {{"kind", "lines"}, {"title", title}, {"x", x}, {"y", y}, {"series", all_series}};
}

/** At most `limit` indices of 0..n-1, evenly spaced, always the first and the last. **/
std::vector<std::size_t> thinned(std::size_t n, std::size_t limit) {
  std::vector<std::size_t> out;
  if (n == 0) return out;
  if (n <= limit) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t k = 0; k < limit; ++k) {
    const std::size_t i = static_cast<std::size_t>(std::llround(
        static_cast<double>(k) * static_cast<double>(n - 1) / static_cast<double>(limit - 1)));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

/** Linear interpolation of y(x) (x increasing); NaN outside. **/
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t i = 0; i + 1 < x.size() && i + 1 < y.size(); ++i)
    if (at >= x[i] && at <= x[i + 1]) {
      const double d = x[i + 1] - x[i];
      return d > 0 ? y[i] + (y[i + 1] - y[i]) * (at - x[i]) / d : y[i];
    }
  return NAN;
}

/** The intervals of x between the boundaries where the tendency is positive. **/
Json growingBands(const std::vector<double>& f, const std::vector<double>& tendency,
                  const std::vector<double>& boundaries) {
  Json bands = Json::array();
  if (f.size() < 2) return bands;
  std::vector<double> edges = {f.front()};
  for (double b : boundaries)
    if (std::isfinite(b)) edges.push_back(b);
  edges.push_back(f.back());
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (interpolate(f, tendency, 0.5 * (edges[i] + edges[i + 1])) > 0.0)
      bands.push_back({edges[i], edges[i + 1]});
  return bands;
}

// --- evolution -------------------------------------------------------------------------

/** Iterations kept in the summary: index k of the level arrays is iteration k. **/
std::size_t evolutionIterations(const ReportFolder& f) {
  const Json* l = f.find("/left/level_dB");
  return l && l->is_array() ? l->size() : 0;
}

struct OrderChange {
  int order = 0;
  std::size_t column = 0;  ///< index in summary "orders"
  double initial[2] = {NAN, NAN}, final[2] = {NAN, NAN};
  double change(int w) const { return final[w] - initial[w]; }
};

std::vector<OrderChange> orderChanges(const ReportFolder& f) {
  std::vector<OrderChange> out;
  const std::vector<double> orders = numbersAt(f, "/orders");
  const std::size_t n = evolutionIterations(f);
  if (n == 0) return out;
  for (std::size_t j = 0; j < orders.size(); ++j) {
    OrderChange c;
    c.order = static_cast<int>(orders[j]);
    c.column = j;
    for (int w = 0; w < 2; ++w) {
      const std::string base = std::string("/") + kWheels[w] + "/level_dB/";
      c.initial[w] = numberAt(f, base + "0/" + str(j));
      c.final[w] = numberAt(f, base + str(n - 1) + "/" + str(j));
    }
    out.push_back(c);
  }
  return out;
}

/** The order of the largest amplitude after the last iteration, as an index of "orders". **/
int dominantColumn(const ReportFolder& f, int wheel) {
  const std::size_t n = evolutionIterations(f);
  if (n == 0) return -1;
  const std::vector<double> a =
      numbersAt(f, std::string("/") + kWheels[wheel] + "/amplitude_um/" + str(n - 1));
  int best = -1;
  for (std::size_t j = 0; j < a.size(); ++j)
    if (std::isfinite(a[j]) && (best < 0 || a[j] > a[static_cast<std::size_t>(best)]))
      best = static_cast<int>(j);
  return best;
}

std::vector<KeyNumber> evolutionKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k;
  k.push_back({"iterations finished", summaryCell(f, "/iterations_done")});
  k.push_back({"wall time", summaryCell(f, "/wall_time_s", "s")});
  const std::size_t n = evolutionIterations(f);
  if (n == 0) return k;
  const std::vector<OrderChange> changes = orderChanges(f);
  for (int w = 0; w < 2; ++w) {
    const std::string wheel = kWheels[w];
    const int j = dominantColumn(f, w);
    if (j < 0) continue;
    const std::string last = str(n - 1), col = str(j);
    k.push_back(
        {wheel + ": largest order after the last iteration", summaryCell(f, "/orders/" + col)});
    k.push_back({wheel + ": its amplitude",
                 summaryCell(f, "/" + wheel + "/amplitude_um/" + last + "/" + col, "µm")});
    k.push_back({wheel + ": its level",
                 summaryCell(f, "/" + wheel + "/level_dB/" + last + "/" + col, "dB re 1 µm")});
    k.push_back({wheel + ": its level at iteration 0",
                 summaryCell(f, "/" + wheel + "/level_dB/0/" + col, "dB re 1 µm")});
    if (n > 1) {
      const OrderChange* best = nullptr;
      for (const OrderChange& c : changes)
        if (std::isfinite(c.change(w)) && (!best || c.change(w) > best->change(w))) best = &c;
      if (best) {
        k.push_back(
            {wheel + ": fastest-growing order", summaryCell(f, "/orders/" + str(best->column))});
        Cell g = decibelChange(best->change(w));
        g.text += " dB";
        k.push_back({wheel + ": its growth since iteration 0", g});
      }
    }
  }
  return k;
}

/** OOR of both wheels at iteration `i` in µm: from the checkpoint, else oor_vs_angle.csv. **/
bool readOor(const ReportFolder& f, std::size_t i, std::vector<double> (&oor_um)[2],
             std::string& why) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint/iteration_%05zu.json", i);
  std::error_code ec;
  if (std::filesystem::exists(f.dir / name, ec)) {
    try {
      const Json c = readJsonFile(f.dir / name);
      for (int w = 0; w < 2; ++w) {
        oor_um[w].clear();
        for (const Json& v : c.at("oor_m").at(kWheels[w]))
          oor_um[w].push_back(v.get<double>() * 1e6);
      }
      return true;
    } catch (const std::exception&) {
      // fall through to the table
    }
  }
  const std::optional<CsvData> t = f.csv("oor_vs_angle.csv", &why);
  if (!t) return false;
  const std::vector<double> it = t->numbers("iteration"), v = t->numbers("oor_um");
  const std::vector<std::string> wheel = t->text("wheel");
  if (it.empty() || v.empty() || wheel.empty()) {
    why = "oor_vs_angle.csv lacks the columns iteration, wheel, oor_um";
    return false;
  }
  for (int w = 0; w < 2; ++w) oor_um[w].clear();
  for (std::size_t r = 0; r < it.size(); ++r)
    if (it[r] == static_cast<double>(i)) oor_um[wheel[r] == "right" ? 1 : 0].push_back(v[r]);
  if (oor_um[0].empty() || oor_um[1].empty()) {
    why = "oor_vs_angle.csv has no rows of iteration " + str(i);
    return false;
  }
  return true;
}

void evolutionPolar(SectionContext& ctx, std::size_t last) {
  std::vector<double> first[2], final[2];
  std::string why;
  if (!readOor(ctx.folder, 0, first, why) || !readOor(ctx.folder, last, final, why)) {
    ctx.page.note("The interactive polar plot of the OOR is not shown: " + why + ".");
    return;
  }
  double peak = 0;
  for (int w = 0; w < 2; ++w)
    for (const auto* v : {&first[w], &final[w]})
      for (double x : *v) peak = std::max(peak, std::abs(x));
  // The same reference circle as the gnuplot figure: a round radius about twice the peak.
  const double offset = std::max(1.0, std::ceil(2.0 * peak / 10.0) * 10.0);
  ctx.page.beginRow();
  for (int w = 0; w < 2; ++w) {
    Json all = Json::array();
    for (int which = 0; which < 2; ++which) {
      const std::vector<double>& v = which == 0 ? first[w] : final[w];
      Json points = Json::array();
      const std::size_t M = v.size(), step = std::max<std::size_t>(1, M / 720);
      for (std::size_t j = 0; j < M; j += step)
        points.push_back({offset + v[j], 360.0 * static_cast<double>(j) / static_cast<double>(M)});
      points.push_back({offset + v[0], 360.0});  // the curve closes
      all.push_back({{"name", which == 0 ? std::string("initial") : "after iteration " + str(last)},
                     {"points", points}});
    }
    ctx.page.chart(
        {{"kind", "polar"},
         {"title", std::string(kWheels[w]) + " wheel: radius deviation [µm] on a circle of " +
                       formatNumber(offset) + " µm"},
         {"offset", offset},
         {"radius_max", offset + 1.2 * peak},
         {"series", all}},
        "tall");
  }
  ctx.page.endRow();
}

void evolutionSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  const std::size_t n = evolutionIterations(f);
  const std::vector<double> orders = numbersAt(f, "/orders");
  if (n == 0 || orders.empty()) {
    ctx.missing("The levels per order", "left.level_dB");
    return;
  }
  const double speed_kmh = resolvedNumber(f, "/speed_kmh");
  const double C = numberAt(f, "/circumference_m");
  const bool with_frequency = std::isfinite(speed_kmh) && std::isfinite(C) && C > 0;
  std::vector<double> frequency;
  for (double o : orders) frequency.push_back(with_frequency ? o * speed_kmh / 3.6 / C : NAN);

  ctx.page.beginSection("OOR roughness level per order", "levels");
  if (!with_frequency)
    ctx.page.note(
        "The frequency of each order is not shown: summary.json has no circumference_m "
        "(written by an older polywear) or resolved.json no speed_kmh.");
  // A checkbox per iteration; with many, the page draws an even selection of them.
  const std::vector<std::size_t> shown = thinned(n, 60);
  if (shown.size() < n)
    ctx.page.note("Showing " + str(shown.size()) + " of the " + str(n) +
                  " iterations (evenly spaced, the first and the last included); every one is in "
                  "oor_orders.csv.");
  Json initial = Json::array();
  for (std::size_t idx : thinned(shown.size(), 12))
    initial.push_back("iteration " + str(shown[idx]));
  Json tooltip = Json::array({{{"label", "order"}, {"from", "x"}}});
  if (with_frequency)
    tooltip.push_back({{"label", "frequency at " + formatNumber(speed_kmh) + " km/h"},
                       {"from", "f"},
                       {"unit", "Hz"}});
  tooltip.push_back({{"label", "level"}, {"from", "y"}, {"unit", "dB re 1 µm"}});
  tooltip.push_back({{"label", "amplitude"}, {"from", "a"}, {"unit", "µm"}});
  for (int w = 0; w < 2; ++w) {
    Json all = Json::array();
    for (std::size_t i : shown) {
      const std::string base = std::string("/") + kWheels[w];
      Json s = series("iteration " + str(i), orders, numbersAt(f, base + "/level_dB/" + str(i)));
      s["extra"] = {{"f", frequency}, {"a", numbersAt(f, base + "/amplitude_um/" + str(i))}};
      all.push_back(s);
    }
    Json spec =
        linesSpec("OOR roughness level per order, " + std::string(kWheels[w]) + " wheel",
                  {{"label", "order"}, {"integer", true}, {"min", 0}, {"max", orders.back() + 1}},
                  axis("roughness level [dB re 1 µm]"), all);
    spec["tooltip"] = tooltip;
    spec["toggle_group"] = "iterations";
    spec["initial"] = initial;
    spec["gradient"] = true;  // early iterations dark, late ones bright
    ctx.page.chart(spec);
  }
  ctx.figure("roughness_levels", "OOR roughness level per order and iteration (gnuplot)");
  ctx.page.endSection();

  ctx.page.beginSection("OOR around the wheel", "polar");
  evolutionPolar(ctx, n - 1);
  ctx.figure("oor_polar", "Initial and final OOR (gnuplot)");
  ctx.page.endSection();

  ctx.page.beginSection("Growing and diminishing orders", "orders");
  if (n < 2) {
    ctx.page.note("No iteration has finished yet: there is no change to show.");
  } else {
    const std::vector<OrderChange> changes = orderChanges(f);
    std::vector<int> grow_both, shrink_both, grow[2];
    std::vector<std::vector<Cell>> rows;
    std::vector<std::string> classes;
    const std::string last = str(n - 1);
    for (const OrderChange& c : changes) {
      const double dl = c.change(0), dr = c.change(1);
      for (int w = 0; w < 2; ++w)
        if (c.change(w) > 0) grow[w].push_back(c.order);
      std::string trend = "mixed";
      if (dl > 0 && dr > 0) {
        trend = "grows";
        grow_both.push_back(c.order);
      } else if (dl < 0 && dr < 0) {
        trend = "diminishes";
        shrink_both.push_back(c.order);
      } else if (dl == 0 && dr == 0) {
        trend = "unchanged";
      }
      const std::string col = str(c.column);
      std::vector<Cell> row = {summaryCell(f, "/orders/" + col),
                               with_frequency ? numberCell(frequency[c.column]) : textCell("n/a")};
      for (int w = 0; w < 2; ++w) {
        row.push_back(summaryCell(f, std::string("/") + kWheels[w] + "/level_dB/0/" + col));
        row.push_back(
            summaryCell(f, std::string("/") + kWheels[w] + "/level_dB/" + last + "/" + col));
        row.push_back(decibelChange(c.change(w)));
      }
      Cell t = textCell(trend);
      t.css = "trend";
      row.push_back(t);
      rows.push_back(row);
      classes.push_back(trend == "grows" ? "grow" : trend == "diminishes" ? "shrink" : "");
    }
    ctx.page.paragraph("Between iteration 0 and iteration " + last + ": growing on both wheels " +
                       orderRanges(grow_both) + "; diminishing on both wheels " +
                       orderRanges(shrink_both) + ". Left wheel growing: " + orderRanges(grow[0]) +
                       "; right wheel growing: " + orderRanges(grow[1]) + ".");
    ctx.page.table({"order",
                    with_frequency ? "frequency [Hz] at " + formatNumber(speed_kmh) + " km/h"
                                   : "frequency [Hz]",
                    "left: level it. 0 [dB]", "left: level it. " + last + " [dB]",
                    "left: change [dB]", "right: level it. 0 [dB]",
                    "right: level it. " + last + " [dB]", "right: change [dB]", "trend"},
                   rows, "Roughness level per order (dB re 1 µm), first and last iteration",
                   classes);
  }
  ctx.figure("wear_per_iteration", "Averaged wear fluctuation per iteration (gnuplot)");
  ctx.page.endSection();
}

void evolutionOverlay(const std::vector<ComparedRun>& runs, ReportPage& page) {
  page.beginSection("Levels per order, overlaid", "overlay");
  for (int w = 0; w < 2; ++w) {
    Json last_levels = Json::array(), growth = Json::array();
    for (const ComparedRun& r : runs) {
      const ReportFolder& f = *r.folder;
      const std::size_t n = evolutionIterations(f);
      if (n == 0) continue;
      const std::vector<double> orders = numbersAt(f, "/orders");
      const std::string base = std::string("/") + kWheels[w] + "/level_dB/";
      const std::vector<double> l0 = numbersAt(f, base + "0"), ln = numbersAt(f, base + str(n - 1));
      std::vector<double> d;
      for (std::size_t j = 0; j < ln.size() && j < l0.size(); ++j) d.push_back(ln[j] - l0[j]);
      last_levels.push_back(series(r.label + " (iteration " + str(n - 1) + ")", orders, ln));
      growth.push_back(series(r.label, orders, d));
    }
    const std::string wheel = kWheels[w];
    page.beginRow();
    page.chart(linesSpec("Level after the last iteration, " + wheel + " wheel",
                         {{"label", "order"}, {"integer", true}}, axis("level [dB re 1 µm]"),
                         last_levels));
    Json g = linesSpec("Change since iteration 0, " + wheel + " wheel (> 0: grows)",
                       {{"label", "order"}, {"integer", true}}, axis("change [dB]"), growth);
    g["y_zero_line"] = true;
    page.chart(g);
    page.endRow();
  }
  page.endSection();
}

// --- wear_frf --------------------------------------------------------------------------

std::vector<KeyNumber> wearFrfKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k = {
      {"method", summaryCell(f, "/method")},
      {"excitation", summaryCell(f, "/excitation")},
      {"wheels", summaryCell(f, "/wheels")},
      {"boundary frequencies", summaryCell(f, "/boundary_frequencies_Hz", "Hz")}};
  const Json* speeds = f.find("/speeds");
  if (speeds && speeds->is_array())
    for (std::size_t i = 0; i < speeds->size(); ++i) {
      const std::string p = "/speeds/" + str(i);
      const double v = numberAt(f, p + "/speed_kmh");
      const std::string at = "at " + formatNumber(v) + " km/h: ";
      k.push_back({at + "boundary orders", summaryCell(f, p + "/boundary_orders")});
      k.push_back({at + "growing orders", summaryCell(f, p + "/growing_orders")});
      k.push_back({at + "dominant order", summaryCell(f, p + "/dominant_order")});
    }
  return k;
}

/** Indices of the sweep points flagged unstable (summary "stable": a boolean per point,
false where the running system is unstable; or wear_frf.csv column "stable", 0 there). **/
std::vector<std::size_t> unstablePoints(const ReportFolder& f) {
  std::vector<std::size_t> out;
  const Json* u = f.find("/stable");
  if (u && u->is_array()) {
    for (std::size_t i = 0; i < u->size(); ++i)
      if (((*u)[i].is_boolean() && !(*u)[i].get<bool>()) ||
          ((*u)[i].is_number() && (*u)[i].get<double>() == 0.0))
        out.push_back(i);
    return out;
  }
  if (std::find(f.csv_files.begin(), f.csv_files.end(), "wear_frf.csv") != f.csv_files.end())
    if (const std::optional<CsvData> t = f.csv("wear_frf.csv"); t && t->has("stable")) {
      const std::vector<double> v = t->numbers("stable");
      for (std::size_t i = 0; i < v.size(); ++i)
        if (std::isfinite(v[i]) && v[i] == 0.0) out.push_back(i);
    }
  return out;
}

void wearFrfSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  const std::vector<double> freq = numbersAt(f, "/frequency_Hz"), amp = numbersAt(f, "/amplitude"),
                            phase = numbersAt(f, "/phase_deg"), et = numbersAt(f, "/tendency"),
                            bounds = numbersAt(f, "/boundary_frequencies_Hz");
  ctx.page.beginSection("Instantaneous-wear FRF and evolution tendency", "frf");
  if (freq.empty() || amp.size() != freq.size() || et.size() != freq.size()) {
    ctx.missing("The FRF", "frequency_Hz, amplitude, tendency");
  } else {
    const Json bands = growingBands(freq, et, bounds);
    const Json extra = {{"order", numbersAt(f, "/order")},
                        {"speed", numbersAt(f, "/speed_kmh")},
                        {"phase", phase},
                        {"amplitude", amp},
                        {"tendency", et}};
    const Json tooltip = Json::array({{{"label", "frequency"}, {"from", "x"}, {"unit", "Hz"}},
                                      {{"label", "order"}, {"from", "order"}},
                                      {{"label", "speed"}, {"from", "speed"}, {"unit", "km/h"}},
                                      {{"label", "|H|"}, {"from", "amplitude"}},
                                      {{"label", "phase"}, {"from", "phase"}, {"unit", "deg"}},
                                      {{"label", "tendency"}, {"from", "tendency"}}});
    const std::vector<std::size_t> unstable = unstablePoints(f);
    auto withUnstable = [&](Json all, const std::vector<double>& y) {
      if (unstable.empty()) return all;
      std::vector<double> ux, uy;
      for (std::size_t i : unstable)
        if (i < freq.size()) {
          ux.push_back(freq[i]);
          uy.push_back(y[i]);
        }
      Json s = series("unstable point", ux, uy, "points");
      s["color"] = "#000000";
      all.push_back(s);
      return all;
    };
    auto frfChart = [&](const std::string& title, const Json& y, const std::vector<double>& values,
                        bool zero) {
      Json s = series("wear FRF", freq, values);
      s["extra"] = extra;
      Json spec =
          linesSpec(title, axis("frequency [Hz]"), y, withUnstable(Json::array({s}), values));
      spec["tooltip"] = tooltip;
      spec["bands"] = bands;
      spec["band_label"] = "growing";
      if (zero) spec["y_zero_line"] = true;
      return spec;
    };
    ctx.page.paragraph(
        "Shaded: the frequency bands where the tendency is positive, so that an "
        "order whose frequency n·V/C lies there grows.");
    ctx.page.chart(frfChart("|H|: m of wear per passage per m of excitation", axis("|H| [-]", true),
                            amp, false),
                   "small");
    ctx.page.chart(
        frfChart("Phase of the wear against the excitation (growing where 90 < |phase| ≤ 180)",
                 {{"label", "phase [deg]"}, {"min", -180}, {"max", 180}, {"interval", 90}}, phase,
                 true),
        "small");
    // The tendency with the orders at each reported speed.
    Json tendency = Json::array();
    Json s = series("tendency", freq, et, "line");
    s["extra"] = extra;
    s["color"] = "#000000";
    tendency.push_back(s);
    std::string why;
    const std::optional<CsvData> o = f.csv("orders_at_speeds.csv", &why);
    if (o && o->has("speed_kmh") && o->has("order") && o->has("frequency_Hz") &&
        o->has("tendency")) {
      const std::vector<double> sp = o->numbers("speed_kmh"), on = o->numbers("order"),
                                of = o->numbers("frequency_Hz"), ot = o->numbers("tendency");
      std::vector<double> speeds;
      for (double v : sp)
        if (std::find(speeds.begin(), speeds.end(), v) == speeds.end()) speeds.push_back(v);
      for (double v : speeds) {
        std::vector<double> x, y, n;
        for (std::size_t r = 0; r < sp.size(); ++r)
          if (sp[r] == v) {
            x.push_back(of[r]);
            y.push_back(ot[r]);
            n.push_back(on[r]);
          }
        Json p = series("orders at " + formatNumber(v) + " km/h", x, y, "points");
        p["extra"] = {{"order", n}, {"tendency", y}};
        tendency.push_back(p);
      }
    } else {
      ctx.page.note("The orders at the reported speeds are not marked: " +
                    (o ? std::string("orders_at_speeds.csv lacks its columns") : why) + ".");
    }
    Json spec = linesSpec("Evolution tendency −cos(ϕ)|H|, normalised (> 0: the order grows)",
                          axis("frequency [Hz]"),
                          {{"label", "tendency"}, {"min", -1}, {"max", 1}, {"interval", 0.5}},
                          withUnstable(tendency, et));
    spec["tooltip"] = Json::array({{{"label", "frequency"}, {"from", "x"}, {"unit", "Hz"}},
                                   {{"label", "order"}, {"from", "order"}},
                                   {{"label", "tendency"}, {"from", "y"}}});
    spec["bands"] = bands;
    spec["band_label"] = "growing";
    spec["y_zero_line"] = true;
    ctx.page.chart(spec);
  }
  ctx.figure("wear_frf", "Instantaneous-wear FRF (gnuplot)");
  ctx.figure("tendency", "Evolution tendency with the orders at the reported speeds (gnuplot)");
  ctx.page.endSection();

  ctx.page.beginSection("Orders at the reported speeds", "speeds");
  const Json* speeds = f.find("/speeds");
  if (!speeds || !speeds->is_array() || speeds->empty()) {
    ctx.missing("The orders per speed", "speeds");
  } else {
    std::vector<std::vector<Cell>> rows;
    for (std::size_t i = 0; i < speeds->size(); ++i) {
      const std::string p = "/speeds/" + str(i);
      rows.push_back({summaryCell(f, p + "/speed_kmh", "km/h"),
                      summaryCell(f, p + "/boundary_orders"), summaryCell(f, p + "/growing_orders"),
                      summaryCell(f, p + "/dominant_order"),
                      summaryCell(f, p + "/orders_on_curve")});
    }
    ctx.page.table({"speed", "boundary orders", "growing orders", "dominant order",
                    "orders on the curve (first, last)"},
                   rows);
    std::string why;
    const std::optional<CsvData> o = f.csv("orders_at_speeds.csv", &why);
    if (o && o->has("speed_kmh") && o->has("order")) {
      const std::vector<double> sp = o->numbers("speed_kmh"), on = o->numbers("order"),
                                of = o->numbers("frequency_Hz"), ot = o->numbers("tendency");
      std::vector<double> speed_list, order_list;
      for (double v : sp)
        if (std::find(speed_list.begin(), speed_list.end(), v) == speed_list.end())
          speed_list.push_back(v);
      for (double v : on)
        if (std::find(order_list.begin(), order_list.end(), v) == order_list.end())
          order_list.push_back(v);
      std::sort(order_list.begin(), order_list.end());
      std::vector<std::string> header = {"order"};
      for (double v : speed_list) {
        header.push_back(formatNumber(v) + " km/h: f [Hz]");
        header.push_back(formatNumber(v) + " km/h: tendency");
      }
      std::vector<std::vector<Cell>> table;
      for (double n : order_list) {
        std::vector<Cell> row = {numberCell(n)};
        for (double v : speed_list) {
          std::size_t r = 0;
          while (r < sp.size() && !(sp[r] == v && on[r] == n)) ++r;
          if (r < sp.size()) {
            row.push_back(numberCell(of[r]));
            Cell t = numberCell(ot[r]);
            t.css = ot[r] > 0 ? "trend grows" : "";
            row.push_back(t);
          } else {
            row.push_back(textCell(""));
            row.push_back(textCell(""));
          }
        }
        table.push_back(row);
      }
      ctx.page.table(header, table,
                     "Tendency of each order at each speed (orders_at_speeds.csv; > 0: grows)");
    } else {
      ctx.page.note("The per-speed table is not shown: " +
                    (o ? std::string("orders_at_speeds.csv lacks its columns") : why) + ".");
    }
  }
  ctx.page.endSection();
}

void wearFrfOverlay(const std::vector<ComparedRun>& runs, ReportPage& page) {
  page.beginSection("FRF and tendency, overlaid", "overlay");
  Json t = Json::array(), a = Json::array(), p = Json::array();
  for (const ComparedRun& r : runs) {
    const std::vector<double> f = numbersAt(*r.folder, "/frequency_Hz");
    t.push_back(series(r.label, f, numbersAt(*r.folder, "/tendency")));
    a.push_back(series(r.label, f, numbersAt(*r.folder, "/amplitude")));
    p.push_back(series(r.label, f, numbersAt(*r.folder, "/phase_deg")));
  }
  Json spec = linesSpec("Evolution tendency (each normalised to its own peak)",
                        axis("frequency [Hz]"), axis("tendency"), t);
  spec["y_zero_line"] = true;
  page.chart(spec);
  page.beginRow();
  page.chart(linesSpec("|H|", axis("frequency [Hz]"), axis("|H| [-]", true), a), "small");
  page.chart(
      linesSpec("Phase", axis("frequency [Hz]"),
                {{"label", "phase [deg]"}, {"min", -180}, {"max", 180}, {"interval", 90}}, p),
      "small");
  page.endRow();
  page.endSection();
}

// --- simulate --------------------------------------------------------------------------

std::vector<KeyNumber> simulateKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k = {
      {"simulated time", summaryCell(f, "/duration_s", "s")},
      {"speed", summaryCell(f, "/speed_m_s", "m/s")},
      {"samples", summaryCell(f, "/samples")},
      {"integrator steps", summaryCell(f, "/steps")},
      {"force evaluations", summaryCell(f, "/force_evaluations")},
      {"wall time", summaryCell(f, "/wall_time_s", "s")},
      {"wall time per simulated second", summaryCell(f, "/wall_s_per_simulated_s", "s")}};
  for (const char* w : kWheels)
    k.push_back({std::string(w) + ": mean normal force",
                 summaryCell(f, std::string("/statistics/") + w + "_normal_force_N/mean", "N")});
  return k;
}

void simulateSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Contact forces", "forces");
  const Json* st = f.find("/statistics");
  if (!st || !st->is_object()) {
    ctx.missing("The force statistics", "statistics");
  } else {
    std::vector<std::vector<Cell>> rows;
    for (const auto& [q, v] : st->items()) {
      std::vector<Cell> row = {textCell(q)};
      for (const char* m : {"mean", "std", "min", "max"})
        row.push_back(summaryCell(f, "/statistics/" + q + "/" + m, "N"));
      rows.push_back(row);
    }
    ctx.page.table({"quantity", "mean", "std", "min", "max"}, rows,
                   "Statistics of the contact forces after settling");
  }
  ctx.figure("contact_forces", "Normal and creep forces");
  ctx.figure("creepages", "Creepages");
  ctx.figure("contact_patch", "Contact semi-axes");
  ctx.figure("body_motion", "Wheelset and sleeper motion, excitation at the contact");
  ctx.page.endSection();
}

// --- compare_wear ----------------------------------------------------------------------

std::vector<KeyNumber> compareWearKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k = {
      {"revolutions", summaryCell(f, "/revolutions")},
      {"smallest correlation of two models", summaryCell(f, "/min_correlation")}};
  const Json* m = f.find("/models");
  if (m && m->is_array())
    for (std::size_t i = 0; i < m->size(); ++i) {
      const std::string p = "/models/" + str(i);
      const Json* label = f.find(p + "/label");
      const std::string name = label && label->is_string() ? label->get<std::string>() : str(i);
      k.push_back({name + ": mean depth per passage", summaryCell(f, p + "/mean_depth_m", "m")});
      k.push_back({name + ": fluctuation / mean", summaryCell(f, p + "/fluctuation_to_mean")});
    }
  return k;
}

void compareWearSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Wear models on one contact history", "models");
  const Json* m = f.find("/models");
  const Json* labels = f.find("/labels");
  if (!m || !m->is_array()) {
    ctx.missing("The models table", "models");
  } else {
    std::vector<std::vector<Cell>> rows;
    for (std::size_t i = 0; i < m->size(); ++i) {
      const std::string p = "/models/" + str(i);
      rows.push_back({summaryCell(f, p + "/label"), summaryCell(f, p + "/plugin"),
                      summaryCell(f, p + "/mean_depth_m", "m"),
                      summaryCell(f, p + "/fluctuation_rms_m", "m"),
                      summaryCell(f, p + "/fluctuation_to_mean"),
                      summaryCell(f, p + "/mean_index_N_per_m2", "N/m²")});
    }
    ctx.page.table({"model", "plug-in", "mean depth per passage", "fluctuation RMS",
                    "fluctuation / mean", "mean wear index"},
                   rows);
  }
  if (labels && labels->is_array()) {
    for (const char* w : kWheels) {
      std::vector<std::vector<Cell>> rows;
      std::vector<std::string> header = {std::string(w) + " wheel"};
      for (const Json& l : *labels)
        header.push_back(l.is_string() ? l.get<std::string>() : l.dump());
      for (std::size_t a = 0; a < labels->size(); ++a) {
        std::vector<Cell> row = {textCell(header[a + 1])};
        for (std::size_t b = 0; b < labels->size(); ++b)
          row.push_back(
              summaryCell(f, std::string("/correlation/") + w + "/" + str(a) + "/" + str(b)));
        rows.push_back(row);
      }
      ctx.page.table(header, rows,
                     std::string("Correlation of the wear fluctuations, ") + w + " wheel");
    }
    // The normalised fluctuations, one check box per model.
    std::string why;
    const std::optional<CsvData> t = f.csv("wear_compare.csv", &why);
    if (t && t->has("angle_deg")) {
      Json all = Json::array();
      for (const Json& l : *labels) {
        const std::string name = l.is_string() ? l.get<std::string>() : l.dump();
        const std::string col = "left_" + name + "_normalised";
        if (!t->has(col)) continue;
        const std::vector<double> x = t->numbers("angle_deg"), y = t->numbers(col);
        std::vector<double> xs, ys;
        for (std::size_t j : thinned(x.size(), 1440)) {
          xs.push_back(x[j]);
          ys.push_back(y[j]);
        }
        all.push_back(series(name, xs, ys, "line"));
      }
      Json spec = linesSpec("Wear fluctuation / its RMS, left wheel: the shapes to compare",
                            {{"label", "wheel angle [deg]"}, {"min", 0}, {"max", 360}},
                            axis("fluctuation / RMS [-]"), all);
      spec["toggle_group"] = "models";
      ctx.page.chart(spec);
    } else {
      ctx.page.note("The interactive fluctuation plot is not shown: " +
                    (t ? std::string("wear_compare.csv has no angle_deg") : why) + ".");
    }
  }
  ctx.figure("wear_compare", "Wear fluctuation per model, raw and normalised");
  ctx.page.endSection();
}

// --- growth_ratio ----------------------------------------------------------------------

std::vector<KeyNumber> growthRatioKeyNumbers(const ReportFolder& f) {
  return {{"B/A of the curve", summaryCell(f, "/curve_ratio")},
          {"largest growth ratio", summaryCell(f, "/max_growth_ratio")},
          {"at the phase", summaryCell(f, "/max_growth_phase_deg", "deg")},
          {"growing phase band", summaryCell(f, "/growing_phase_band_deg", "deg")}};
}

void growthRatioSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Growth of one order after one update", "map");
  std::string why;
  const std::optional<CsvData> m = f.csv("growth_ratio_map.csv", &why);
  if (m && m->has("wear_to_oor_ratio") && m->has("phase_deg") && m->has("growth_ratio")) {
    // The figure's quantity: (G − 1)/(B/A) → −cos ϕ for small B/A, over log10(B/A).
    const std::vector<double> r = m->numbers("wear_to_oor_ratio"), ph = m->numbers("phase_deg"),
                              g = m->numbers("growth_ratio");
    std::vector<double> x, v;
    for (std::size_t i = 0; i < r.size(); ++i) {
      x.push_back(std::log10(r[i]));
      v.push_back((g[i] - 1.0) / r[i]);
    }
    ctx.page.chart(heatMapSpec("(G − 1)/(B/A): > 0 the order grows", "log10(B/A)",
                               "phase of wear against OOR [deg]", "(G − 1)/(B/A)", x, ph, v),
                   "tall");
  } else {
    ctx.page.note("The interactive map is not shown: " +
                  (m ? std::string("growth_ratio_map.csv lacks its columns") : why) + ".");
  }
  ctx.figure("growth_ratio_map", "Growth map (gnuplot)");
  const std::optional<CsvData> c = f.csv("growth_ratio_curve.csv", &why);
  if (c && c->has("phase_deg") && c->has("growth_change_ppm")) {
    Json spec = linesSpec(
        "Growth ratio at B/A = " + formatShort(numberAt(f, "/curve_ratio")),
        {{"label", "phase of wear against OOR [deg]"}, {"min", 0}, {"max", 360}, {"interval", 45}},
        axis("G − 1 [ppm]"),
        Json::array(
            {series("G − 1", c->numbers("phase_deg"), c->numbers("growth_change_ppm"), "line")}));
    spec["bands"] = Json::array({{90, 270}});
    spec["band_label"] = "growing (cos ϕ < 0)";
    spec["y_zero_line"] = true;
    ctx.page.chart(spec, "small");
  }
  ctx.figure("growth_ratio_curve", "Growth ratio over the phase (gnuplot)");
  ctx.page.endSection();
}

void growthRatioOverlay(const std::vector<ComparedRun>& runs, ReportPage& page) {
  page.beginSection("Growth curves, overlaid", "overlay");
  Json all = Json::array();
  for (const ComparedRun& r : runs)
    if (const std::optional<CsvData> c = r.folder->csv("growth_ratio_curve.csv"))
      all.push_back(
          series(r.label, c->numbers("phase_deg"), c->numbers("growth_change_ppm"), "line"));
  page.chart(linesSpec("G − 1 over the phase", {{"label", "phase [deg]"}, {"min", 0}, {"max", 360}},
                       axis("G − 1 [ppm]"), all));
  page.endSection();
}

// --- excitation_sample -----------------------------------------------------------------

std::vector<KeyNumber> excitationSampleKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k;
  if (const Json* r = f.find("/rail/rms_mm"); r && r->is_object())
    for (const auto& [name, v] : r->items())
      k.push_back({"rail " + name + " RMS", summaryCell(f, "/rail/rms_mm/" + name, "mm")});
  for (const char* w : kWheels)
    if (f.find(std::string("/wheel/") + w)) {
      k.push_back({std::string(w) + " wheel OOR RMS",
                   summaryCell(f, std::string("/wheel/") + w + "/rms_um", "µm")});
      k.push_back({std::string(w) + " wheel OOR peak to peak",
                   summaryCell(f, std::string("/wheel/") + w + "/peak_to_peak_um", "µm")});
    }
  if (f.find("/support"))
    for (const char* m : {"min_factor", "mean_factor", "max_factor"})
      k.push_back(
          {std::string("support stiffness ") + m, summaryCell(f, std::string("/support/") + m)});
  return k;
}

void excitationSampleSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("The excitation", "excitation");
  if (const Json* r = f.find("/rail/rms_mm"); r && r->is_object()) {
    std::vector<std::vector<Cell>> rows;
    for (const auto& [name, v] : r->items())
      rows.push_back({textCell(name), summaryCell(f, "/rail/rms_mm/" + name, "mm"),
                      summaryCell(f, "/rail/closed_form_rms_mm/" + name, "mm"),
                      summaryCell(f, "/rail/peak_to_peak_mm/" + name, "mm")});
    ctx.page.table({"component", "RMS", "RMS of the target PSD (closed form)", "peak to peak"},
                   rows, "Rail irregularity of this realisation");
  }
  ctx.figure("rail_excitation", "Excitation along the track");
  ctx.figure("psd", "PSD of the rail irregularity against the target");
  ctx.figure("wheel_oor", "Wheel out-of-roundness and its orders");
  ctx.page.endSection();
}

// --- profile_check ---------------------------------------------------------------------

std::vector<KeyNumber> profileCheckKeyNumbers(const ReportFolder& f) {
  return {{"equivalent conicity", summaryCell(f, "/equivalent_conicity")},
          {"at the amplitude", summaryCell(f, "/conicity_amplitude_mm", "mm")},
          {"Klingel wavelength", summaryCell(f, "/klingel_wavelength_m", "m")},
          {"centred rolling radius", summaryCell(f, "/centred_rolling_radius_m", "m")},
          {"contact spacing", summaryCell(f, "/contact_spacing_m", "m")},
          {"Δr at the largest shift", summaryCell(f, "/delta_r_at_max_shift_mm", "mm")},
          {"two-point contact at shifts", summaryCell(f, "/two_point_shift_ranges_mm", "mm")}};
}

Json conicitySeries(const ReportFolder& f, const std::string& name, std::string* why) {
  const std::optional<CsvData> c = f.csv("conicity.csv", why);
  if (!c || !c->has("amplitude_mm") || !c->has("equivalent_conicity")) return nullptr;
  return series(name, c->numbers("amplitude_mm"), c->numbers("equivalent_conicity"));
}

void profileCheckSection(SectionContext& ctx) {
  ctx.page.beginSection("Contact geometry", "geometry");
  std::string why = "conicity.csv lacks its columns";
  const Json s = conicitySeries(ctx.folder, "equivalent conicity", &why);
  if (!s.is_null())
    ctx.page.chart(
        linesSpec("Equivalent conicity (EN 15302) over the amplitude", axis("amplitude [mm]"),
                  axis("equivalent conicity [-]"), Json::array({s})),
        "small");
  else
    ctx.page.note("The conicity curve is not shown: " + why + ".");
  ctx.figure("profile_check", "Wheel on rail with the contact points, and Δr(y)");
  ctx.page.endSection();
}

void profileCheckOverlay(const std::vector<ComparedRun>& runs, ReportPage& page) {
  page.beginSection("Conicity, overlaid", "overlay");
  Json all = Json::array();
  for (const ComparedRun& r : runs) {
    const Json s = conicitySeries(*r.folder, r.label, nullptr);
    if (!s.is_null()) all.push_back(s);
  }
  page.chart(linesSpec("Equivalent conicity over the amplitude", axis("amplitude [mm]"),
                       axis("equivalent conicity [-]"), all));
  page.endSection();
}

// --- convergence -----------------------------------------------------------------------

std::vector<KeyNumber> convergenceKeyNumbers(const ReportFolder& f) {
  const std::vector<double> n = numbersAt(f, "/revolutions");
  std::vector<KeyNumber> k = {
      {"revolutions averaged",
       n.empty() ? textCell("n/a") : summaryCell(f, "/revolutions/" + str(n.size() - 1))},
      {"std after them",
       n.empty() ? textCell("n/a") : summaryCell(f, "/std_m/" + str(n.size() - 1), "m")},
      {"local minima at revolutions", summaryCell(f, "/local_minima_revolutions")},
      {"L / C", summaryCell(f, "/wavelength_over_circumference")},
      {"the excitation repeats after revolutions", summaryCell(f, "/repeat_revolutions")}};
  return k;
}

void convergenceSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Convergence in revolutions", "convergence");
  const std::vector<double> n = numbersAt(f, "/revolutions");
  if (n.empty()) {
    ctx.missing("The convergence curve", "revolutions");
  } else {
    Json all = Json::array({series("left", n, numbersAt(f, "/left_std_m")),
                            series("right", n, numbersAt(f, "/right_std_m")),
                            series("both (RMS of the two)", n, numbersAt(f, "/std_m"))});
    ctx.page.chart(linesSpec("Std of the averaged instantaneous wear around the circumference",
                             {{"label", "revolutions averaged"}, {"integer", true}},
                             axis("std [m per passage]", true), all));
  }
  ctx.figure("convergence", "Convergence (gnuplot)");
  ctx.page.endSection();
}

void convergenceOverlay(const std::vector<ComparedRun>& runs, ReportPage& page) {
  page.beginSection("Convergence, overlaid", "overlay");
  Json all = Json::array();
  for (const ComparedRun& r : runs)
    all.push_back(
        series(r.label, numbersAt(*r.folder, "/revolutions"), numbersAt(*r.folder, "/std_m")));
  page.chart(linesSpec("Std of the averaged wear",
                       {{"label", "revolutions averaged"}, {"integer", true}},
                       axis("std [m per passage]", true), all));
  page.endSection();
}

// --- linearity -------------------------------------------------------------------------

std::vector<KeyNumber> linearityKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k = {
      {"relative residual, both wheels", summaryCell(f, "/relative_residual")},
      {"highest order kept", summaryCell(f, "/max_order")}};
  for (const char* w : kWheels) {
    const std::string p = std::string("/") + w;
    k.push_back({std::string(w) + ": relative residual", summaryCell(f, p + "/relative_residual")});
    k.push_back(
        {std::string(w) + ": RMS, both excitations", summaryCell(f, p + "/rms_both_m", "m")});
    k.push_back({std::string(w) + ": RMS, OOR alone", summaryCell(f, p + "/rms_oor_alone_m", "m")});
    k.push_back(
        {std::string(w) + ": RMS, track alone", summaryCell(f, p + "/rms_track_alone_m", "m")});
  }
  return k;
}

void linearitySection(SectionContext& ctx) {
  ctx.page.beginSection("Linearity of the wear fluctuation", "linearity");
  ctx.page.paragraph(
      "The wear fluctuation from both excitations together against the sum of "
      "each alone; the relative residual is RMS(both − sum) / RMS(both).");
  ctx.figure("linearity",
             "Wear fluctuation from each excitation, both, their sum and the residual");
  ctx.page.endSection();
}

// --- contact_phase ---------------------------------------------------------------------

std::vector<KeyNumber> contactPhaseKeyNumbers(const ReportFolder& f) {
  const std::vector<double> fr = numbersAt(f, "/frequency_Hz");
  std::vector<KeyNumber> k = {{"order of the harmonic", summaryCell(f, "/order")},
                              {"frequencies", numberCell(static_cast<double>(fr.size()))}};
  if (f.find("/speed_kmh")) k.push_back({"speed", summaryCell(f, "/speed_kmh", "km/h")});
  if (!fr.empty()) {
    k.push_back({"from", summaryCell(f, "/frequency_Hz/0", "Hz")});
    k.push_back({"to", summaryCell(f, "/frequency_Hz/" + str(fr.size() - 1), "Hz")});
  }
  return k;
}

/** The responses of one channel and wheel: summary /CHANNEL/WHEEL/QUANTITY (or, from an
older polywear, /CHANNEL/QUANTITY, the mean of both wheels). **/
std::vector<std::pair<std::string, std::string>> contactPhaseGroups(const ReportFolder& f) {
  std::vector<std::pair<std::string, std::string>> g;  // (label, pointer)
  for (const char* channel : {"oor", "rail"}) {
    const Json* c = f.find(std::string("/") + channel);
    if (!c || !c->is_object()) continue;
    const std::string what = std::string(channel) == "oor" ? "wheel OOR" : "rail irregularity";
    bool per_wheel = false;
    for (const char* wheel : {"left", "right"})
      if (c->contains(wheel)) {
        per_wheel = true;
        g.push_back({what + ", " + wheel + " wheel", std::string("/") + channel + "/" + wheel});
      }
    if (!per_wheel) g.push_back({what + " (mean of both wheels)", std::string("/") + channel});
  }
  return g;
}

void contactPhaseSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Amplitude and phase of the contact responses", "responses");
  const std::vector<double> fr = numbersAt(f, "/frequency_Hz");
  const auto groups = contactPhaseGroups(f);
  for (const auto& [what, base] : groups) {
    const Json* c = f.find(base);
    Json phase = Json::array(), amp = Json::array();
    for (const auto& [q, v] : c->items()) {
      if (!v.is_object()) continue;
      const std::string p = base + "/" + q;
      phase.push_back(series(q, fr, numbersAt(f, p + "/phase_deg")));
      const Json* unit = f.find(p + "/unit");
      amp.push_back(
          series(q + (unit && unit->is_string() ? " [" + unit->get<std::string>() + "]" : ""), fr,
                 numbersAt(f, p + "/amplitude")));
    }
    Json ps =
        linesSpec("Phase of each response against the " + what, axis("frequency [Hz]"),
                  {{"label", "phase [deg]"}, {"min", -180}, {"max", 180}, {"interval", 90}}, phase);
    ps["toggle_group"] = "responses to the " + what;
    ctx.page.chart(ps);
    Json as = linesSpec("Amplitude of each response per m of " + what, axis("frequency [Hz]"),
                        axis("amplitude per m", true), amp);
    as["toggle_group"] = "responses to the " + what;
    ctx.page.chart(as);
  }
  if (groups.empty()) ctx.missing("The responses", "oor or rail");
  if (fr.size() == 1) {
    ctx.figure("contact_phase_at_speed", "Phases and relative amplitudes at one speed (gnuplot)");
  } else {
    ctx.figure("contact_phase_amplitude", "Amplitudes (gnuplot)");
    ctx.figure("contact_phase_phase", "Phases (gnuplot)");
  }
  ctx.page.endSection();
}

void contactPhaseOverlay(const std::vector<ComparedRun>& runs, ReportPage& page) {
  page.beginSection("Phase of the wear, overlaid", "overlay");
  Json all = Json::array();
  for (const ComparedRun& r : runs)
    for (const auto& [what, base] : contactPhaseGroups(*r.folder))
      if (r.folder->find(base + "/wear_depth"))
        all.push_back(series(r.label + " (" + what + ")", numbersAt(*r.folder, "/frequency_Hz"),
                             numbersAt(*r.folder, base + "/wear_depth/phase_deg")));
  page.chart(linesSpec("Phase of the wear against the excitation", axis("frequency [Hz]"),
                       {{"label", "phase [deg]"}, {"min", -180}, {"max", 180}, {"interval", 90}},
                       all));
  page.endSection();
}

// --- wear_map ----------------------------------------------------------------------------

std::string listText(const Json* v) {
  if (!v || !v->is_array()) return "–";
  std::vector<int> n;
  for (const Json& e : *v)
    if (e.is_number()) n.push_back(static_cast<int>(std::lround(e.get<double>())));
  return orderRanges(n);
}

std::vector<KeyNumber> wearMapKeyNumbers(const ReportFolder& f) {
  const std::vector<double> v = numbersAt(f, "/speeds_kmh");
  std::vector<KeyNumber> k = {{"input", summaryCell(f, "/input_kind")},
                              {"speeds", numberCell(static_cast<double>(v.size()))},
                              {"lowest order", summaryCell(f, "/first_order")},
                              {"highest order", summaryCell(f, "/last_order")}};
  if (!v.empty()) {
    k.push_back({"from", summaryCell(f, "/speeds_kmh/0", "km/h")});
    k.push_back({"to", summaryCell(f, "/speeds_kmh/" + str(v.size() - 1), "km/h")});
  }
  const Json* cases = f.find("/cases");
  if (cases && cases->is_array())
    for (std::size_t c = 0; c < cases->size(); ++c) {
      const Json* l = f.find("/cases/" + str(c) + "/label");
      const std::string label = l && l->is_string() ? l->get<std::string>() : "case " + str(c + 1);
      k.push_back({label + ": dominant orders over the speeds",
                   textCell(listText(f.find("/cases/" + str(c) + "/dominant_order")))});
    }
  return k;
}

void wearMapSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Evolution tendency over order and speed", "map");
  std::string why;
  const std::optional<CsvData> t = f.csv("wear_map.csv", &why);
  const Json* cases = f.find("/cases");
  if (!t || !t->has("speed_kmh") || !t->has("order") || !t->has("tendency")) {
    ctx.page.note(
        "The map is not shown: " + (t ? std::string("wear_map.csv lacks a column") : why) + ".");
  } else {
    const std::vector<double> sp = t->numbers("speed_kmh"), on = t->numbers("order"),
                              et = t->numbers("tendency");
    const std::vector<double> cs =
        t->has("traction_case") ? t->numbers("traction_case") : std::vector<double>(sp.size(), 1.0);
    const std::size_t n_cases = cases && cases->is_array() ? cases->size() : 1;
    for (std::size_t c = 0; c < std::max<std::size_t>(n_cases, 1); ++c) {
      std::vector<double> x, y, v;
      for (std::size_t i = 0; i < sp.size(); ++i)
        if (static_cast<std::size_t>(std::lround(cs[i])) == c + 1) {
          x.push_back(sp[i]);
          y.push_back(on[i]);
          v.push_back(et[i]);
        }
      const Json* l = f.find("/cases/" + str(c) + "/label");
      const std::string label = l && l->is_string() ? ", " + l->get<std::string>() : "";
      ctx.page.chart(heatMapSpec("Tendency over speed and order" + label + " (> 0: grows)",
                                 "speed [km/h]", "order", "tendency", x, y, v),
                     "tall");
    }
  }
  if (cases && cases->is_array()) {
    Json all = Json::array();
    for (std::size_t c = 0; c < cases->size(); ++c) {
      const Json* l = f.find("/cases/" + str(c) + "/label");
      all.push_back(series(l && l->is_string() ? l->get<std::string>() : "case " + str(c + 1),
                           numbersAt(f, "/speeds_kmh"),
                           numbersAt(f, "/cases/" + str(c) + "/dominant_order")));
    }
    ctx.page.chart(linesSpec("Dominant order against speed", axis("speed [km/h]"),
                             {{"label", "dominant order"}, {"integer", true}}, all));
    for (std::size_t c = 0; c < cases->size(); ++c) {
      const Json* sp = f.find("/cases/" + str(c) + "/speeds");
      if (!sp || !sp->is_array()) continue;
      std::vector<std::vector<Cell>> rows;
      for (std::size_t i = 0; i < sp->size(); ++i) {
        const std::string p = "/cases/" + str(c) + "/speeds/" + str(i);
        std::string b;
        const Json* bs = f.find(p + "/boundaries");
        if (bs && bs->is_array())
          for (const Json& e : *bs) {
            if (!b.empty()) b += "; ";
            b += "order " + formatShort(e.value("order", NAN)) + " (" +
                 formatShort(e.value("frequency_Hz", NAN)) + " Hz)";
            if (e.contains("mode") && e["mode"].is_string())
              b += " ≈ " + e["mode"].get<std::string>();
          }
        rows.push_back({summaryCell(f, p + "/speed_kmh", "km/h"), summaryCell(f, p + "/stable"),
                        textCell(b.empty() ? "none" : b),
                        textCell(listText(f.find(p + "/growing_orders"))),
                        summaryCell(f, p + "/dominant_order")});
      }
      const Json* l = f.find("/cases/" + str(c) + "/label");
      ctx.page.table(
          {"speed", "stable", "boundaries (nearest mode)", "growing orders", "dominant order"},
          rows, l && l->is_string() ? l->get<std::string>() : "");
    }
  } else {
    ctx.missing("The per-speed table", "cases");
  }
  for (const std::string& fig : f.figures)
    if (fig.rfind("figures/wear_map", 0) == 0)
      ctx.figure(fig.substr(8, fig.size() - 12), "Tendency map (gnuplot)");
  ctx.figure("dominant_order", "Dominant order against speed (gnuplot)");
  ctx.page.endSection();
}

// --- modes -------------------------------------------------------------------------------

std::vector<KeyNumber> modesKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k = {
      {"P2, rigid contact (METHOD §5)", summaryCell(f, "/p2_rigid_contact_estimate_Hz", "Hz")}};
  const Json* sp = f.find("/speeds");
  if (sp && sp->is_array())
    for (std::size_t i = 0; i < sp->size() && i < 4; ++i) {
      const std::string p = "/speeds/" + str(i);
      const std::string at = "at " + formatShort(numberAt(f, p + "/speed_kmh")) + " km/h: ";
      k.push_back({at + "largest growth rate", summaryCell(f, p + "/growth_rate_1_per_s", "1/s")});
      const Json* m = f.find(p + "/modes");
      k.push_back({at + "modes", numberCell(m && m->is_array() ? double(m->size()) : NAN)});
    }
  return k;
}

void modesSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Modes of the running system", "modes");
  const Json* sp = f.find("/speeds");
  if (!sp || !sp->is_array()) {
    ctx.missing("The modes", "speeds");
  } else {
    for (std::size_t i = 0; i < sp->size(); ++i) {
      const std::string p = "/speeds/" + str(i);
      const Json* modes = f.find(p + "/modes");
      if (!modes || !modes->is_array()) continue;
      std::vector<std::vector<Cell>> rows;
      for (std::size_t m = 0; m < modes->size(); ++m) {
        const std::string q = p + "/modes/" + str(m);
        std::string shares;
        const Json* e = f.find(q + "/energy_shares");
        if (e && e->is_object()) {
          std::vector<std::pair<double, std::string>> v;
          for (const auto& [k, x] : e->items())
            if (x.is_number()) v.push_back({x.get<double>(), k});
          std::sort(v.rbegin(), v.rend());
          for (std::size_t j = 0; j < v.size() && j < 3; ++j)
            shares +=
                (j ? ", " : "") + v[j].second + " " + formatShort(100.0 * v[j].first, 3) + " %";
        }
        rows.push_back({summaryCell(f, q + "/undamped_frequency_Hz", "Hz"),
                        summaryCell(f, q + "/frequency_Hz", "Hz"),
                        summaryCell(f, q + "/damping_ratio"), summaryCell(f, q + "/name"),
                        textCell(shares)});
      }
      ctx.page.table({"undamped frequency", "damped frequency", "damping ratio", "mode",
                      "largest shares of the kinetic energy"},
                     rows, "at " + formatShort(numberAt(f, p + "/speed_kmh")) + " km/h");
    }
  }
  ctx.figure("mode_shapes", "Share of each body and direction in each mode's kinetic energy");
  ctx.figure("mode_frequencies", "Frequencies over speed");
  ctx.page.endSection();
}

// --- track_tendency ------------------------------------------------------------------------

std::vector<KeyNumber> trackTendencyKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k = {{"speed", summaryCell(f, "/speed_kmh", "km/h")},
                              {"operating point", summaryCell(f, "/operating_point")},
                              {"orders ranked highest, evolution loop",
                               textCell(listText(f.find("/prediction/ranked_orders_loop")))},
                              {"orders ranked highest, running",
                               textCell(listText(f.find("/prediction/ranked_orders_running")))}};
  const Json* in = f.find("/inputs");
  if (in && in->is_object())
    for (const auto& [name, v] : in->items())
      k.push_back(
          {name + ": dominant order", summaryCell(f, "/inputs/" + name + "/dominant_order")});
  return k;
}

void trackTendencySection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  ctx.page.beginSection("Tendency of each kind of input", "inputs");
  std::string why;
  const std::optional<CsvData> t = f.csv("transfers.csv", &why);
  const Json* in = f.find("/inputs");
  if (t && t->has("input") && t->has("order") && t->has("tendency") && in && in->is_object()) {
    const std::vector<std::string> kind = t->text("input");
    const std::vector<double> o = t->numbers("order"), e = t->numbers("tendency");
    Json all = Json::array();
    for (const auto& [name, v] : in->items()) {
      std::vector<double> x, y;
      for (std::size_t i = 0; i < kind.size(); ++i)
        if (kind[i] == name) {
          x.push_back(o[i]);
          y.push_back(e[i]);
        }
      all.push_back(series(v.value("label", name), x, y));
    }
    Json spec = linesSpec("Tendency of each input (each normalised; > 0: grows)",
                          {{"label", "order"}, {"integer", true}},
                          {{"label", "tendency"}, {"min", -1}, {"max", 1}}, all);
    spec["y_zero_line"] = true;
    ctx.page.chart(spec);
    std::vector<std::vector<Cell>> rows;
    for (const auto& [name, v] : in->items()) {
      std::string b;
      if (v.contains("boundaries") && v["boundaries"].is_array())
        for (const Json& x : v["boundaries"]) {
          if (!b.empty()) b += "; ";
          b += formatShort(x.value("frequency_Hz", NAN)) + " Hz";
          if (x.contains("mode") && x["mode"].is_string())
            b += " ≈ " + x["mode"].get<std::string>();
        }
      rows.push_back({textCell(v.value("label", name)), textCell(b.empty() ? "none" : b),
                      textCell(listText(f.find("/inputs/" + name + "/growing_orders"))),
                      summaryCell(f, "/inputs/" + name + "/dominant_order"),
                      summaryCell(f, "/inputs/" + name + "/largest_other_part_ratio")});
    }
    ctx.page.table({"input", "boundaries (nearest mode)", "growing orders", "dominant order",
                    "largest |other part| / |transfer|"},
                   rows);
  } else {
    ctx.page.note("The transfers are not shown: " +
                  (t ? std::string("transfers.csv or summary.json lacks a column or key") : why) +
                  ".");
  }
  ctx.figure("tendency_by_input", "Tendency of each input (gnuplot)");
  ctx.page.endSection();
  ctx.page.beginSection("Combined indicator under the random track", "indicator");
  const std::vector<double> n = numbersAt(f, "/orders");
  if (n.empty()) {
    ctx.missing("The indicator", "orders");
  } else {
    Json all = Json::array({series("evolution loop", n, numbersAt(f, "/prediction/loop_change_dB")),
                            series("running", n, numbersAt(f, "/prediction/running_change_dB"))});
    ctx.page.chart(linesSpec("Predicted change of each order's RMS amplitude per wheel",
                             {{"label", "order"}, {"integer", true}}, axis("change [dB]"), all));
  }
  ctx.figure("indicator", "OOR feedback, track forcing and the predicted change (gnuplot)");
  ctx.page.endSection();
}

// --- compare_contact -------------------------------------------------------------------

std::vector<std::string> compareContactLabels(const ReportFolder& f) {
  std::vector<std::string> out;
  if (const Json* l = f.find("/labels"); l && l->is_array())
    for (const Json& v : *l) out.push_back(v.is_string() ? v.get<std::string>() : v.dump());
  return out;
}

std::vector<KeyNumber> compareContactKeyNumbers(const ReportFolder& f) {
  std::vector<KeyNumber> k = {
      {"speed", summaryCell(f, "/speed_kmh", "km/h")},
      {"μN of the creep curves", summaryCell(f, "/creep_contact/muN_N", "N")}};
  const std::vector<std::string> labels = compareContactLabels(f);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string p = "/models/" + str(i);
    if (f.find(p + "/frf")) {
      k.push_back({labels[i] + ": dominant order", summaryCell(f, p + "/frf/dominant_order")});
      k.push_back({labels[i] + ": boundary frequencies",
                   summaryCell(f, p + "/frf/boundary_frequencies_Hz", "Hz")});
    }
    if (f.find(p + "/creep"))
      k.push_back({labels[i] + ": one solution", summaryCell(f, p + "/creep/solve_time_us", "µs")});
  }
  return k;
}

/** The curves of creep_curves.csv for one curve name, one series per model. **/
Json creepChart(const ReportFolder& f, const CsvData& t, const std::string& curve,
                const std::string& x_column, double x_scale, const std::string& y_column,
                double y_sign, const std::string& title, const std::string& x_label,
                const std::string& y_label) {
  const std::vector<std::string> model = t.text("model"), name = t.text("curve");
  const std::vector<double> x = t.numbers(x_column), y = t.numbers(y_column);
  Json all = Json::array();
  for (const std::string& label : compareContactLabels(f)) {
    std::vector<double> xs, ys;
    for (std::size_t r = 0; r < model.size() && r < name.size() && r < x.size() && r < y.size();
         ++r)
      if (model[r] == label && name[r] == curve) {
        xs.push_back(x[r] * x_scale);
        ys.push_back(y_sign * y[r]);
      }
    all.push_back(series(label, xs, ys, "line"));
  }
  Json spec = linesSpec(title, axis(x_label), axis(y_label), all);
  spec["toggle_group"] = "models";
  return spec;
}

void compareContactSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  const std::vector<std::string> labels = compareContactLabels(f);
  if (labels.empty()) {
    ctx.missing("The models", "labels");
    return;
  }
  if (f.find("/creep_contact")) {
    ctx.page.beginSection("Creep curves at one contact", "creep");
    ctx.page.paragraph(
        "Every model on the same contact: N = " +
        formatShort(numberAt(f, "/creep_contact/normal_force_N")) +
        " N, a = " + formatShort(numberAt(f, "/creep_contact/semi_axes_m/a") * 1e3) +
        " mm, b = " + formatShort(numberAt(f, "/creep_contact/semi_axes_m/b") * 1e3) +
        " mm, μ = " + formatShort(numberAt(f, "/creep_contact/friction_coefficient")) +
        ". Kalker's linear force alone reaches μN at ξ* = " +
        formatShort(numberAt(f, "/creep_contact/saturation_creepage/longitudinal")) +
        ", η* = " + formatShort(numberAt(f, "/creep_contact/saturation_creepage/lateral")) +
        ", φ* = " + formatShort(numberAt(f, "/creep_contact/saturation_creepage/spin_1_per_m")) +
        " 1/m. The initial slope of a model is written as an effective coefficient on its own "
        "ellipse, next to Kalker's (ratio 1: the linear theory).");
    std::vector<std::vector<Cell>> rows;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string p = "/models/" + str(i) + "/creep";
      rows.push_back({textCell(labels[i]), summaryCell(f, p + "/initial_slope/C11/ratio"),
                      summaryCell(f, p + "/initial_slope/C22/ratio"),
                      summaryCell(f, p + "/initial_slope/C23_lateral_force/ratio"),
                      summaryCell(f, p + "/initial_slope/C23_spin_moment/ratio"),
                      summaryCell(f, p + "/initial_slope/C33/ratio"),
                      summaryCell(f, p + "/saturation/longitudinal/full_slip_over_muN"),
                      summaryCell(f, p + "/saturation/lateral/full_slip_over_muN"),
                      summaryCell(f, p + "/saturation/combined/full_slip_over_muN"),
                      summaryCell(f, p + "/spin_peak_lateral_force_over_muN"),
                      summaryCell(f, p + "/solve_time_us", "µs")});
    }
    ctx.page.table({"model", "C11 / Kalker", "C22 / Kalker", "C23 (Fy of φ) / Kalker",
                    "C23 (Mz of η) / Kalker", "C33 / Kalker", "|F|/μN full slip: ξ", "η",
                    "combined", "spin: peak |Fy|/μN", "one solution"},
                   rows,
                   "Initial slopes against Kalker's coefficients, saturation and cost "
                   "(creep_table.csv has the coefficients themselves)");
    std::string why;
    const std::optional<CsvData> t = f.csv("creep_curves.csv", &why);
    if (t && t->has("model") && t->has("curve") && t->has("resultant_over_muN")) {
      ctx.page.beginRow();
      ctx.page.chart(creepChart(f, *t, "longitudinal", "creepage_longitudinal", 1e3,
                                "force_longitudinal_over_muN", -1.0, "Longitudinal creepage alone",
                                "ξ [‰]", "−Fx / μN"),
                     "small");
      ctx.page.chart(creepChart(f, *t, "lateral", "creepage_lateral", 1e3, "force_lateral_over_muN",
                                -1.0, "Lateral creepage alone", "η [‰]", "−Fy / μN"),
                     "small");
      ctx.page.endRow();
      ctx.page.beginRow();
      ctx.page.chart(
          creepChart(f, *t, "spin", "creepage_spin_1_per_m", 1.0, "force_lateral_over_muN", -1.0,
                     "Spin alone: lateral force", "φ [1/m]", "−Fy / μN"),
          "small");
      ctx.page.chart(creepChart(f, *t, "combined", "path_position", 1.0, "resultant_over_muN", 1.0,
                                "Combined path (creepage = s × its end)", "s", "|F| / μN"),
                     "small");
      ctx.page.endRow();
    } else {
      ctx.page.note("The interactive creep curves are not shown: " +
                    (t ? std::string("creep_curves.csv lacks its columns") : why) + ".");
    }
    ctx.figure("creep_curves", "Creep curves of every model (gnuplot)");
    ctx.figure("solve_cost", "Wall time of one contact solution per model");
    ctx.page.endSection();
  }
  if (f.find("/frf")) {
    ctx.page.beginSection("Wear FRF and growing orders per model", "frf");
    std::vector<std::vector<Cell>> rows;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string p = "/models/" + str(i) + "/frf";
      rows.push_back({textCell(labels[i]), summaryCell(f, p + "/boundary_frequencies_Hz", "Hz"),
                      summaryCell(f, p + "/boundary_orders"), summaryCell(f, p + "/growing_orders"),
                      summaryCell(f, p + "/dominant_order"), summaryCell(f, p + "/max_amplitude"),
                      summaryCell(f, p + "/mean_wear_depth_m", "m"), summaryCell(f, p + "/stable"),
                      summaryCell(f, p + "/critical_speed_kmh", "km/h")});
    }
    ctx.page.table(
        {"model", "boundary frequencies", "boundary orders", "growing orders", "dominant order",
         "largest |H|", "mean wear per passage", "stable running state", "linear critical speed"},
        rows, "Per model at " + formatShort(numberAt(f, "/speed_kmh")) + " km/h");
    const std::vector<double> freq = numbersAt(f, "/frf/frequency_Hz"),
                              order = numbersAt(f, "/frf/order");
    Json tendency = Json::array(), amplitude = Json::array();
    for (std::size_t i = 0; i < labels.size(); ++i) {
      Json s = series(labels[i], freq, numbersAt(f, "/frf/tendency/" + str(i)));
      s["extra"] = {{"order", order}};
      tendency.push_back(s);
      amplitude.push_back(series(labels[i], freq, numbersAt(f, "/frf/amplitude/" + str(i))));
    }
    Json spec =
        linesSpec("Evolution tendency per model, each normalised (> 0: the order grows)",
                  axis("frequency [Hz]"),
                  {{"label", "tendency"}, {"min", -1}, {"max", 1}, {"interval", 0.5}}, tendency);
    spec["y_zero_line"] = true;
    spec["toggle_group"] = "models";
    spec["tooltip"] = Json::array({{{"label", "frequency"}, {"from", "x"}, {"unit", "Hz"}},
                                   {{"label", "order"}, {"from", "order"}},
                                   {{"label", "tendency"}, {"from", "y"}}});
    ctx.page.chart(spec);
    Json a = linesSpec("|H|: m of wear per passage per m of excitation", axis("frequency [Hz]"),
                       axis("|H| [-]", true), amplitude);
    a["toggle_group"] = "models";
    ctx.page.chart(a, "small");
    ctx.figure("tendency_overlay", "Tendency per model, the dominant order labelled (gnuplot)");
    ctx.figure("frf_overlay", "FRF per model (gnuplot)");
    ctx.page.endSection();
  }
  if (f.find("/evolution")) {
    ctx.page.beginSection("Evolution per model", "evolution");
    std::vector<std::vector<Cell>> rows;
    std::string links;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string p = "/evolution/models/" + str(i);
      rows.push_back({textCell(labels[i]), summaryCell(f, p + "/status"),
                      summaryCell(f, p + "/iterations_done"), summaryCell(f, p + "/growing_orders"),
                      summaryCell(f, p + "/largest_order_at_end"),
                      summaryCell(f, p + "/fastest_growing_order")});
      if (const Json* d = f.find(p + "/folder"); d && d->is_string())
        links += "<li><a href=\"" + escapeHtml(d->get<std::string>()) + "/index.html\">" +
                 escapeHtml(labels[i]) + "</a></li>";
    }
    ctx.page.table({"model", "status", "iterations", "orders that grew (left wheel)",
                    "largest order at the end", "fastest-growing order"},
                   rows);
    const std::vector<double> orders = numbersAt(f, "/evolution/orders");
    Json levels = Json::array();
    for (std::size_t i = 0; i < labels.size(); ++i)
      levels.push_back(
          series(labels[i], orders,
                 numbersAt(f, "/evolution/models/" + str(i) + "/left_level_change_dB")));
    Json spec = linesSpec("Change of the level per order over the run, left wheel (> 0: grew)",
                          axis("order"), axis("level change [dB]"), levels);
    spec["y_zero_line"] = true;
    spec["toggle_group"] = "models";
    ctx.page.chart(spec);
    ctx.figure("evolution_levels", "Levels after the last iteration per model (gnuplot)");
    if (!links.empty())
      ctx.page.html("<p>Each model's evolution is a results folder of its own:</p><ul>" + links +
                    "</ul>");
    ctx.page.endSection();
  }
}

void compareContactOverlay(const std::vector<ComparedRun>& runs, ReportPage& page) {
  page.beginSection("Tendency per model, overlaid", "overlay");
  Json all = Json::array();
  for (const ComparedRun& r : runs) {
    const std::vector<std::string> labels = compareContactLabels(*r.folder);
    const std::vector<double> freq = numbersAt(*r.folder, "/frf/frequency_Hz");
    for (std::size_t i = 0; i < labels.size(); ++i)
      all.push_back(series(r.label + ": " + labels[i], freq,
                           numbersAt(*r.folder, "/frf/tendency/" + str(i))));
  }
  Json spec = linesSpec("Evolution tendency (each normalised to its own peak)",
                        axis("frequency [Hz]"), axis("tendency"), all);
  spec["y_zero_line"] = true;
  page.chart(spec);
  page.endSection();
}

const std::vector<TypeReport>& typeReports() {
  static const std::vector<TypeReport> types = {
      {"evolution", &evolutionSection, &evolutionKeyNumbers, &evolutionOverlay},
      {"wear_frf", &wearFrfSection, &wearFrfKeyNumbers, &wearFrfOverlay},
      {"simulate", &simulateSection, &simulateKeyNumbers, nullptr},
      {"compare_wear", &compareWearSection, &compareWearKeyNumbers, nullptr},
      {"growth_ratio", &growthRatioSection, &growthRatioKeyNumbers, &growthRatioOverlay},
      {"excitation_sample", &excitationSampleSection, &excitationSampleKeyNumbers, nullptr},
      {"profile_check", &profileCheckSection, &profileCheckKeyNumbers, &profileCheckOverlay},
      {"convergence", &convergenceSection, &convergenceKeyNumbers, &convergenceOverlay},
      {"linearity", &linearitySection, &linearityKeyNumbers, nullptr},
      {"contact_phase", &contactPhaseSection, &contactPhaseKeyNumbers, &contactPhaseOverlay},
      {"wear_map", &wearMapSection, &wearMapKeyNumbers, nullptr},
      {"modes", &modesSection, &modesKeyNumbers, nullptr},
      {"track_tendency", &trackTendencySection, &trackTendencyKeyNumbers, nullptr},
      {"compare_contact", &compareContactSection, &compareContactKeyNumbers,
       &compareContactOverlay}};
  return types;
}

void flatten(const ReportFolder& f, const Json& v, const std::string& path,
             std::vector<KeyNumber>& out) {
  if (out.size() >= 200) return;
  if (v.is_object()) {
    for (const auto& [k, sub] : v.items()) flatten(f, sub, path + "/" + k, out);
    return;
  }
  // Long arrays are data, not key numbers: they are in the tables.
  if (v.is_array()) {
    bool flat = v.size() <= 8;
    for (const Json& e : v) flat = flat && !e.is_object() && !e.is_array();
    if (!flat) return;
  }
  out.push_back({path.substr(1), summaryCell(f, path)});
}

}  // namespace

// --- shared parts ----------------------------------------------------------------------

void SectionContext::figure(const std::string& stem, const std::string& caption) {
  const std::string file = "figures/" + stem + ".png";
  if (folder.hasFigure(stem)) {
    page.image(file, caption);
    shown.insert(file);
  } else if (std::find(folder.undrawn.begin(), folder.undrawn.end(), stem) !=
             folder.undrawn.end()) {
    page.note("The figure " + file +
              " was not drawn (gnuplot missing or failed); its script and data are "
              "in figures/, and `polywear plot` redraws it.");
  }
}

void SectionContext::missing(const std::string& what, const std::string& key) {
  page.note(what + " cannot be shown: summary.json has no " + key +
            (folder.summary.is_object()
                 ? " (written by another polywear version, or the run has not got "
                   "that far)"
                 : " (there is no readable summary.json)") +
            ".");
}

const TypeReport* findTypeReport(const std::string& type) {
  for (const TypeReport& t : typeReports())
    if (t.type == type) return &t;
  return nullptr;
}

std::vector<KeyNumber> genericKeyNumbers(const ReportFolder& folder) {
  std::vector<KeyNumber> out;
  if (folder.summary.is_object()) flatten(folder, folder.summary, "", out);
  return out;
}

Json heatMapSpec(const std::string& title, const std::string& x_label, const std::string& y_label,
                 const std::string& value_label, const std::vector<double>& x,
                 const std::vector<double>& y, const std::vector<double>& value) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (std::isfinite(x[i])) xs.push_back(x[i]);
    if (std::isfinite(y[i])) ys.push_back(y[i]);
  }
  for (auto* v : {&xs, &ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  // A grid finer than a screen's pixels shows nothing more; thin it evenly.
  const std::vector<std::size_t> kx = thinned(xs.size(), 200), ky = thinned(ys.size(), 200);
  std::map<double, int> ix, iy;
  Json xv = Json::array(), yv = Json::array();
  for (std::size_t k = 0; k < kx.size(); ++k) {
    ix[xs[kx[k]]] = static_cast<int>(k);
    xv.push_back(formatShort(xs[kx[k]]));
  }
  for (std::size_t k = 0; k < ky.size(); ++k) {
    iy[ys[ky[k]]] = static_cast<int>(k);
    yv.push_back(formatShort(ys[ky[k]]));
  }
  Json cells = Json::array();
  double limit = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size() && i < value.size(); ++i) {
    const auto a = ix.find(x[i]), b = iy.find(y[i]);
    if (a == ix.end() || b == iy.end() || !std::isfinite(value[i])) continue;
    cells.push_back({a->second, b->second, value[i]});
    limit = std::max(limit, std::abs(value[i]));
  }
  return {{"kind", "heatmap"},
          {"title", title},
          {"x", {{"label", x_label}, {"values", xv}}},
          {"y", {{"label", y_label}, {"values", yv}}},
          {"value_label", value_label},
          {"value_limit", limit > 0 ? limit : 1.0},
          {"high_label", "grows"},
          {"low_label", "diminishes"},
          {"series", Json::array()},
          {"cells", cells}};
}

bool addHeatMapFromCsv(SectionContext& ctx, const std::string& csv, const std::string& x_column,
                       const std::string& y_column, const std::string& value_column,
                       const std::string& title, const std::string& x_label,
                       const std::string& y_label, const std::string& value_label) {
  std::string why;
  const std::optional<CsvData> t = ctx.folder.csv(csv, &why);
  if (!t || !t->has(x_column) || !t->has(y_column) || !t->has(value_column)) {
    ctx.page.note(
        "The map of " + csv + " is not shown: " +
        (t ? csv + " lacks a column " + x_column + ", " + y_column + " or " + value_column : why) +
        ".");
    return false;
  }
  ctx.page.chart(heatMapSpec(title, x_label, y_label, value_label, t->numbers(x_column),
                             t->numbers(y_column), t->numbers(value_column)),
                 "tall");
  return true;
}

void genericSection(SectionContext& ctx) {
  const ReportFolder& f = ctx.folder;
  // A tidy speed × order map of the tendency (wear maps) gets a heat map wherever it is.
  for (const std::string& csv : f.csv_files) {
    // The header first: the large tables of other types need not be read.
    const std::vector<std::string> h = CsvData::readHeader(f.dir / csv);
    auto has = [&](const char* c) { return std::find(h.begin(), h.end(), c) != h.end(); };
    if (!has("speed_kmh") || !has("order") || !has("tendency")) continue;
    std::string why;
    const std::optional<CsvData> t = f.csv(csv, &why);
    if (!t || !t->has("speed_kmh") || !t->has("order") || !t->has("tendency")) continue;
    std::vector<double> speeds = t->numbers("speed_kmh"), orders = t->numbers("order");
    std::sort(speeds.begin(), speeds.end());
    std::sort(orders.begin(), orders.end());
    if (std::unique(speeds.begin(), speeds.end()) - speeds.begin() < 3 ||
        std::unique(orders.begin(), orders.end()) - orders.begin() < 2)
      continue;
    ctx.page.beginSection("Map: " + csv, "map-" + csv);
    addHeatMapFromCsv(ctx, csv, "speed_kmh", "order", "tendency",
                      "Evolution tendency over speed and order (> 0: grows)", "speed [km/h]",
                      "order", "tendency");
    ctx.page.endSection();
  }
  std::vector<std::string> rest;
  for (const std::string& fig : f.figures)
    if (!ctx.shown.count(fig)) rest.push_back(fig);
  if (!rest.empty()) {
    ctx.page.beginSection(ctx.shown.empty() ? "Figures" : "Other figures", "figures");
    for (const std::string& fig : rest) ctx.page.image(fig, fig.substr(8));
    ctx.page.endSection();
  }
}

void addRunWarnings(const ReportFolder& f, ReportPage& page) {
  for (const std::string& p : f.problems) page.addWarning(p);
  if (const Json* c = f.find("/contact_loss"); c && c->is_object()) {
    std::string s = "Contact loss";
    if (c->contains("wheel")) s += " of the " + c->value("wheel", std::string()) + " wheel";
    if (c->contains("iteration")) s += " in iteration " + (*c)["iteration"].dump();
    if (c->contains("time_s")) s += " at t = " + formatShort((*c)["time_s"].get<double>()) + " s";
    if (c->contains("track_position_m"))
      s += ", track position " + formatShort((*c)["track_position_m"].get<double>()) + " m";
    page.addWarning(s + ": the wheel left the rail, and the run stopped there.");
  }
  if (const Json* o = f.find("/oor_limit"); o && o->is_object()) {
    auto num = [&](const char* k) {
      return o->contains(k) && (*o)[k].is_number() ? formatShort((*o)[k].get<double>())
                                                   : std::string("?");
    };
    page.addWarning("OOR limit: after iteration " + num("iteration") + " the " +
                    o->value("wheel", std::string("?")) + " wheel's OOR is " +
                    num("peak_to_peak_um") + " µm peak to peak, beyond the limit of " +
                    num("limit_um") +
                    " µm (evolution.max_oor_peak_to_peak_um); the last update changed it by " +
                    num("update_rms_um") + " µm RMS.");
  }
  for (const char* key : {"/refreshed", "/refreshed_iterations"})
    if (const Json* r = f.find(key); r && r->is_array() && !r->empty()) {
      std::string list;
      for (std::size_t i = 0; i < r->size() && i < 30; ++i)
        list += (i ? ", " : "") +
                ((*r)[i].is_object() ? (*r)[i].value("iteration", Json()).dump() : (*r)[i].dump());
      page.addWarning("The transfer functions were refreshed during the run, at iterations " +
                      list + (r->size() > 30 ? ", ..." : "") + ".");
    }
  const std::vector<std::size_t> unstable = unstablePoints(f);
  if (!unstable.empty()) {
    const std::vector<double> fr = numbersAt(f, "/frequency_Hz");
    std::string list;
    for (std::size_t k = 0; k < unstable.size() && k < 30; ++k)
      list += (k ? ", " : "") + (unstable[k] < fr.size() ? formatShort(fr[unstable[k]]) + " Hz"
                                                         : "#" + str(unstable[k]));
    page.addWarning(str(unstable.size()) + " sweep point(s) flagged unstable: " + list +
                    (unstable.size() > 30 ? ", ..." : "") +
                    ". Their transfer is marked in the charts; read it with care.");
  }
  if (const Json* w = f.find("/warnings"); w && w->is_array())
    for (const Json& s : *w) page.addWarning(s.is_string() ? s.get<std::string>() : s.dump());
  if (!f.undrawn.empty())
    page.addWarning("Figures not drawn (gnuplot missing or failed): " + join(f.undrawn, ", ") +
                    ". Their scripts and data are in figures/; `polywear plot " +
                    f.dir.filename().string() + "` redraws them.");
}

}  // namespace polywear::report
