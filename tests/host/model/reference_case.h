/** @file The reference model of the model tests (its suspension and sleeper values, the
reference profiles) and a harmonic OOR, shared by the tests of this folder. **/
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/schema.h"
#include "model/vehicle_model.h"
#include "model/wheelset_system.h"

namespace polywear::model::fixture {

/** The reference model file (validated, its defaults filled in). **/
inline Json referenceModelJson() {
  Json m = {{"wheelset", {{"mass_kg", 3562}}},
            {"primary_suspension",
             {{"preload_N", 105000},
              {"stiffness_longitudinal_N_per_m", 3.6e7},
              {"stiffness_lateral_N_per_m", 4.8e6},
              {"stiffness_vertical_N_per_m", 2.9e6},
              {"damping_vertical_N_s_per_m", 4e4}}},
            {"sleeper",
             {{"mass_kg", 308},
              {"ballast_stiffness_vertical_N_per_m", 5.4e8},
              {"ballast_damping_vertical_N_s_per_m", 1.5e5}}}};
  Diagnostics d;
  validateSchema(vehicleModelSchema(), m, "", d, SchemaContext{});
  EXPECT_TRUE(d.empty()) << (d.empty() ? "" : d.items()[0].str());
  return m;
}

/** ΔR(θ) = A sin nθ on n points. **/
inline PeriodicGrid harmonicOor(int order, double amplitude_m, std::size_t n = 4096) {
  constexpr double kTwoPi = 6.283185307179586476925;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = amplitude_m * std::sin(order * kTwoPi * static_cast<double>(i) / static_cast<double>(n));
  return PeriodicGrid(v);
}

}  // namespace polywear::model::fixture
