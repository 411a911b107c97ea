/** Experiment type `profile_check`: the rigid contact geometry of a wheel/rail profile
pair on a track, as a user-facing check of the pair before it goes into a simulation.

For every lateral shift y of the wheelset on the track the wheelset is rolled until both
wheels touch their rails (the kinematic state); the rolling-radius difference
Δr(y) = r_left − r_right, the contact points on wheels and rails, the rolling radii and
the contact angles go to profile_check.csv. The equivalent conicity follows from Δr by
the method of EN 15302 Annex B (integration of the non-linear kinematic equation, see
geometry/conicity.h), at the amplitude the standard uses (3 mm by default) in
summary.json and over a range of amplitudes in conicity.csv. **/
#include <array>
#include <cmath>
#include <limits>

#include "core/text.h"
#include "geometry/conicity.h"
#include "geometry/geometry_config.h"
#include "results/figure.h"
#include "workflows/experiment.h"
#include "workflows/registry.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

Json schema() {
  Json s = Json::parse(R"json({
    "type": "object",
    "required": ["type"],
    "properties": {
      "type": {"type": "string"},
      "title": {"type": "string", "description": "free text"},
      "description": {"type": "string", "description": "free text"},
      "profile_check": {
        "type": "object",
        "properties": {
          "lateral_shift_max_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.03, "default": 0.01,
                                  "unit": "m", "description": "lateral shifts of the wheelset from −this to +this"},
          "lateral_shift_step_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.001, "default": 1e-4,
                                   "unit": "m", "description": "step of the lateral shift"},
          "conicity_amplitude_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.02, "default": 0.003,
                                   "unit": "m", "description": "amplitude of the equivalent conicity in summary.json (EN 15302: 3 mm)"},
          "conicity_amplitude_step_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.005, "default": 2.5e-4,
                                        "unit": "m", "description": "amplitude step of the conicity curve"},
          "figure_shift_step_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.01, "default": 5e-4,
                                  "unit": "m", "description": "contact points are drawn every this much lateral shift"}
        }
      }
    }
  })json");
  s["properties"]["wheelset_geometry"] = geometry::wheelsetGeometrySchema();
  return s;
}

void check(const Json& config, Diagnostics& diag) {
  geometry::checkWheelsetGeometry(config["wheelset_geometry"], "/wheelset_geometry", diag);
  const Json& p = config["profile_check"];
  const double ymax = p["lateral_shift_max_m"], step = p["lateral_shift_step_m"];
  if (step > ymax)
    diag.add(
        "/profile_check/lateral_shift_step_m",
        "must be <= lateral_shift_max_m (" + formatNumber(ymax) + "), got " + formatNumber(step));
  const double amp = p["conicity_amplitude_m"];
  if (amp >= ymax)
    diag.add("/profile_check/conicity_amplitude_m", "must be < lateral_shift_max_m (" +
                                                        formatNumber(ymax) +
                                                        ") so that the motion stays inside the "
                                                        "computed shifts, got " +
                                                        formatNumber(amp));
}

/** Shift ranges (mm) over which `flag` holds, as [from, to] pairs. **/
Json ranges(const std::vector<double>& y_mm, const std::vector<bool>& flag) {
  Json out = Json::array();
  for (std::size_t i = 0; i < y_mm.size();) {
    if (!flag[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < y_mm.size() && flag[j + 1]) ++j;
    out.push_back({y_mm[i], y_mm[j]});
    i = j + 1;
  }
  return out;
}

Json finiteOrNull(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

void run(RunContext& ctx) {
  const Json& p = ctx.config["profile_check"];
  const double ymax = p["lateral_shift_max_m"], step = p["lateral_shift_step_m"];
  const double amp = p["conicity_amplitude_m"], amp_step = p["conicity_amplitude_step_m"];
  const double fig_step = p["figure_shift_step_m"];

  ctx.progress.start("contact geometry table", 1.0);
  const std::unique_ptr<geometry::WheelsetGeometry> g =
      geometry::buildWheelsetGeometry(ctx.config["wheelset_geometry"], "/wheelset_geometry");
  ctx.progress.finish();

  const int half = static_cast<int>(std::floor(ymax / step + 1e-9));
  const std::size_t n = static_cast<std::size_t>(2 * half + 1);
  std::vector<double> y_m(n), y_mm(n), roll_mrad(n), dr_mm(n), dr_table_mm(n);
  std::array<std::vector<double>, 2> radius, yw, yw_prof, yr, zr, angle, gap_um, two;
  std::vector<bool> two_any(n);
  const char* side_name[2] = {"left", "right"};
  for (auto* v : {&radius, &yw, &yw_prof, &yr, &zr, &angle, &gap_um, &two})
    for (auto& s : *v) s.resize(n);
  std::vector<geometry::KinematicState> states(n);

  ctx.progress.start("profile check", static_cast<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const double y = step * (static_cast<int>(k) - half);
    const geometry::KinematicState st = g->calcKinematicState(y);
    states[k] = st;
    y_m[k] = y;
    y_mm[k] = std::round(1e6 * y) / 1e3;  // whole micrometres, free of the step's rounding
    roll_mrad[k] = 1e3 * st.roll_rad;
    dr_mm[k] =
        1e3 * (st.contacts[0].contact.rolling_radius_m - st.contacts[1].contact.rolling_radius_m);
    // The same from the contact table the dynamics reads (by default the elastic contact
    // point: the pressure centre of the loaded patch, not the rigid minimum-gap point).
    {
      geometry::WheelRailContact l, r;
      g->find(0, y, st.roll_rad, l);
      g->find(1, y, st.roll_rad, r);
      dr_table_mm[k] = 1e3 * (l.rolling_radius_m - r.rolling_radius_m);
    }
    for (std::uint32_t s = 0; s < 2; ++s) {
      const geometry::ContactPoint& c = st.contacts[s];
      radius[s][k] = c.contact.rolling_radius_m;
      yw[s][k] = 1e3 * c.contact.y_wheel_m;
      yw_prof[s][k] = 1e3 * c.y_wheel_profile_m;
      yr[s][k] = 1e3 * c.contact.y_rail_m;
      zr[s][k] = 1e3 * (g->getRailTopDepth(s) - g->getRailProfile(s).calcZ(c.y_rail_profile_m));
      angle[s][k] = c.contact.contact_angle_rad * 180.0 / kPi;
      gap_um[s][k] = std::isfinite(c.contact.second_gap_m)
                         ? 1e6 * c.contact.second_gap_m
                         : std::numeric_limits<double>::quiet_NaN();
      two[s][k] = c.contact.two_point ? 1.0 : 0.0;
    }
    two_any[k] = two[0][k] > 0.0 || two[1][k] > 0.0;
    ctx.progress.update(static_cast<double>(k + 1),
                        "lateral shift " + formatNumber(1e3 * y) + " mm");
  }
  ctx.progress.finish();

  CsvTable table;
  table.add("lateral_shift_mm", y_mm)
      .add("roll_mrad", roll_mrad)
      .add("delta_r_mm", dr_mm)
      .add("delta_r_contact_table_mm", dr_table_mm);
  for (std::uint32_t s = 0; s < 2; ++s) {
    const std::string pre = side_name[s];
    table.add(pre + "_rolling_radius_m", radius[s])
        .add(pre + "_contact_wheel_y_mm", yw[s])
        .add(pre + "_contact_wheel_profile_y_mm", yw_prof[s])
        .add(pre + "_contact_rail_y_mm", yr[s])
        .add(pre + "_contact_rail_z_mm", zr[s])
        .add(pre + "_contact_angle_deg", angle[s])
        .add(pre + "_two_point", two[s])
        .add(pre + "_second_gap_um", gap_um[s]);
  }
  ctx.results.writeCsv("profile_check.csv", table);

  // Equivalent conicity, EN 15302 Annex B, with e = half the centred contact spacing.
  const double e = 0.5 * g->contactSpacing(), r0 = g->centredRollingRadius();
  std::vector<double> dr_m(n), dr_table_m(n);
  for (std::size_t k = 0; k < n; ++k) {
    dr_m[k] = 1e-3 * dr_mm[k];
    dr_table_m[k] = 1e-3 * dr_table_mm[k];
  }
  const double conicity = geometry::calcEquivalentConicity(y_m, dr_m, amp, e, r0);
  const double conicity_table = geometry::calcEquivalentConicity(y_m, dr_table_m, amp, e, r0);
  auto wavelengthOf = [&](double c) {
    return std::isfinite(c) && c > 0.0 ? geometry::calcKlingelWavelength(c, e, r0)
                                       : std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<double> amps, cons, waves, cons_table, waves_table;
  for (double a = amp_step; a < ymax - 1e-12; a += amp_step) {
    const double c = geometry::calcEquivalentConicity(y_m, dr_m, a, e, r0);
    const double ct = geometry::calcEquivalentConicity(y_m, dr_table_m, a, e, r0);
    amps.push_back(1e3 * a);
    cons.push_back(c);
    waves.push_back(wavelengthOf(c));
    cons_table.push_back(ct);
    waves_table.push_back(wavelengthOf(ct));
  }
  CsvTable con;
  con.add("amplitude_mm", amps)
      .add("equivalent_conicity", cons)
      .add("wavelength_m", waves)
      .add("equivalent_conicity_contact_table", cons_table)
      .add("wavelength_contact_table_m", waves_table);
  ctx.results.writeCsv("conicity.csv", con);

  // Figure: the left wheel and rail with the contact points, and Δr(y).
  const geometry::KinematicState& centre = states[static_cast<std::size_t>(half)];
  const double z_axle = g->getReferenceAxleHeight() + centre.z_axle_m;
  const double cphi = std::cos(centre.roll_rad), sphi = std::sin(centre.roll_rad);
  const geometry::Profile& wheel = g->getWheelProfile(0);
  const geometry::Profile& rail = g->getRailProfile(0);
  const double r_nom = g->getSetup().nominal_radius_m, w0 = wheel.calcZ(0.0);
  auto wheelPoint = [&](double u, double& y_out, double& z_out) {
    const double r = r_nom + wheel.calcZ(u) - w0, yw_ = g->getWheelOffset(0) + u;
    y_out = 1e3 * (yw_ * cphi + r * sphi);
    z_out = 1e3 * (z_axle + yw_ * sphi - r * cphi);
  };
  std::vector<double> ry, rz, wy, wz;
  for (std::size_t i = 0; i < rail.size(); ++i) {
    ry.push_back(1e3 * (g->getRailOffset(0) + rail.y()[i]));
    rz.push_back(1e3 * (g->getRailTopDepth(0) - rail.z()[i]));
  }
  for (double u = wheel.yMin(); u <= wheel.yMax(); u += 2e-4) {
    double a = 0.0, b = 0.0;
    wheelPoint(u, a, b);
    wy.push_back(a);
    wz.push_back(b);
  }
  std::vector<double> cs, cyr, czr, cyw, czw;
  const int every = std::max(1, static_cast<int>(std::lround(fig_step / step)));
  for (std::size_t k = 0; k < n; k += static_cast<std::size_t>(every)) {
    cs.push_back(y_mm[k]);
    cyr.push_back(yr[0][k]);
    czr.push_back(zr[0][k]);
    double a = 0.0, b = 0.0;
    wheelPoint(states[k].contacts[0].y_wheel_profile_m, a, b);
    cyw.push_back(a);
    czw.push_back(b);
  }
  Figure fig("profile_check", 1000, 900);
  const std::string f_rail = fig.addData("rail", CsvTable().add("y_mm", ry).add("z_mm", rz));
  const std::string f_wheel = fig.addData("wheel", CsvTable().add("y_mm", wy).add("z_mm", wz));
  const std::string f_cont = fig.addData("contacts", CsvTable()
                                                         .add("lateral_shift_mm", cs)
                                                         .add("rail_y_mm", cyr)
                                                         .add("rail_z_mm", czr)
                                                         .add("wheel_y_mm", cyw)
                                                         .add("wheel_z_mm", czw));
  const std::string f_dr =
      fig.addData("delta_r", CsvTable()
                                 .add("lateral_shift_mm", y_mm)
                                 .add("delta_r_mm", dr_mm)
                                 .add("delta_r_contact_table_mm", dr_table_mm));
  const double y_rail_top = 1e3 * g->getRailOffset(0);
  fig.setScript(
      "set multiplot layout 2,1\n"
      "set title \"Left wheel on its rail (centred wheelset): contact points for lateral shifts ±" +
      formatNumber(1e3 * ymax) +
      " mm\"\n"
      "set xlabel \"lateral position from the track centre [mm]\"\n"
      "set ylabel \"height above the rail top [mm]\"\n"
      "set xrange [" +
      formatNumber(std::round(y_rail_top - 60.0)) + ":" +
      formatNumber(std::round(y_rail_top + 45.0)) +
      "]\nset yrange [-25:35]\n"
      "set cblabel \"lateral shift [mm]\"\nset palette defined (0 \"blue\", 1 \"grey\", 2 "
      "\"red\")\n"
      "set key top left\n"
      "plot \"" +
      f_rail +
      "\" using 1:2 with lines lw 2 lc rgb \"black\" title \"rail\", \\\n"
      "     \"" +
      f_wheel +
      "\" using 1:2 with lines lw 2 lc rgb \"#555555\" title \"wheel\", \\\n"
      "     \"" +
      f_cont +
      "\" using 2:3:1 with points pt 7 ps 0.8 palette title \"contact on rail\", \\\n"
      "     \"" +
      f_cont +
      "\" using 4:5:1 with points pt 6 ps 0.8 palette title \"contact on wheel\"\n"
      "unset colorbox\nset autoscale\n"
      "set title \"Rolling-radius difference, equivalent conicity " +
      (std::isfinite(conicity) ? formatNumber(std::round(conicity * 1e4) / 1e4)
                               : std::string("n/a")) +
      " at " + formatNumber(1e3 * amp) +
      " mm (EN 15302 Annex B)\"\n"
      "set xlabel \"lateral shift of the wheelset (to the left) [mm]\"\n"
      "set ylabel \"Δr = r_{left} − r_{right} [mm]\"\n"
      "set key top left\n"
      "plot \"" +
      f_dr +
      "\" using 1:2 with lines lw 2 lc rgb \"black\" title \"rigid contact points\", \\\n"
      "     \"" +
      f_dr +
      "\" using 1:3 with lines lw 1.5 dt 2 lc rgb \"#d62728\" title \"contact table of the "
      "dynamics\"\n"
      "unset multiplot\n");
  fig.render(ctx.results);

  Json summary = {
      {"type", "profile_check"},
      {"equivalent_conicity", finiteOrNull(conicity)},
      {"conicity_amplitude_mm", 1e3 * amp},
      {"conicity_method", "EN 15302 Annex B: integration of the non-linear kinematic equation"},
      {"klingel_wavelength_m", finiteOrNull(wavelengthOf(conicity))},
      {"equivalent_conicity_contact_table", finiteOrNull(conicity_table)},
      {"klingel_wavelength_contact_table_m", finiteOrNull(wavelengthOf(conicity_table))},
      {"contact_table_note",
       "from the contact points the dynamics reads (the elastic contact point by default: the "
       "pressure centre of the loaded patch), at the rigid kinematic roll"},
      {"centred_rolling_radius_m", r0},
      {"contact_spacing_m", g->contactSpacing()},
      {"delta_r_at_max_shift_mm", dr_mm.back()},
      {"two_point_shift_ranges_mm", ranges(y_mm, two_any)},
      {"files", {"profile_check.csv", "conicity.csv", "figures/profile_check.png"}}};
  ctx.results.writeJson("summary.json", summary);
}

}  // namespace

ExperimentType profileCheckExperiment() {
  return {"profile_check",
          "contact geometry of a wheel/rail profile pair: Δr(y), contact points, equivalent "
          "conicity (EN 15302)",
          &schema, &check, &run};
}

}  // namespace polywear
