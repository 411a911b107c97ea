// Cost of the wheel–rail contact geometry: one table lookup (what every force
// evaluation of the dynamics pays, target ≤ 0.2 µs), the table build (paid once per
// run) with the rigid and the elastic contact point, and one elastic contact, on
// S1002 / 60E1 1:40 with the default table (±15 mm at 0.1 mm, 11 rolls over ±10 mrad).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "geometry/geometry_config.h"
#include "geometry/profile.h"
#include "geometry/wheelset_geometry.h"

namespace {

using namespace polywear::geometry;

WheelsetGeometrySetup standardSetup() {
  // S1002 on 60E1 at 1:40, the defaults of the section.
  WheelsetGeometrySetup s = defaultWheelsetGeometrySetup();
  s.nominal_radius_m = 0.46;
  return s;
}

const WheelsetGeometry& standard() {
  static const WheelsetGeometry g(standardSetup());
  return g;
}

/** Lookups at states a running wheelset visits: lateral motion within ±8 mm, roll
within ±2 mrad, both wheels, spread over many table cells (so the cache sees a
realistic access pattern rather than one cell). **/
void BM_TableLookup(benchmark::State& state) {
  const WheelsetGeometry& g = standard();
  std::vector<double> ys, phis;
  for (int k = 0; k < 4096; ++k) {
    ys.push_back(8e-3 * std::sin(0.7 * k));
    phis.push_back(2e-3 * std::sin(1.3 * k + 0.5));
  }
  WheelRailContact out;
  std::size_t k = 0;
  for (auto _ : state) {
    g.find(static_cast<std::uint32_t>(k & 1u), ys[k & 4095u], phis[k & 4095u], out);
    benchmark::DoNotOptimize(out);
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TableLookup);

/** The exact search that the table replaces, for comparison. **/
void BM_ExactSearch(benchmark::State& state) {
  const WheelsetGeometry& g = standard();
  std::size_t k = 0;
  for (auto _ : state) {
    const ContactPoint c = g.calcContact(static_cast<std::uint32_t>(k & 1u),
                                         8e-3 * std::sin(0.7 * static_cast<double>(k)), 0.0);
    benchmark::DoNotOptimize(c);
    ++k;
  }
}
BENCHMARK(BM_ExactSearch)->Unit(benchmark::kMicrosecond);

/** Argument 0: the rigid contact point; 1: the elastic one (a virtual-penetration
solve at every node, at the default 122.5 kN). **/
void BM_TableBuild(benchmark::State& state) {
  WheelsetGeometrySetup s = standardSetup();
  s.elastic.table_contact_point =
      state.range(0) ? TableContactPoint::VirtualPenetration : TableContactPoint::Rigid;
  for (auto _ : state) {
    const WheelsetGeometry g(s);
    benchmark::DoNotOptimize(g.centredRollingRadius());
  }
}
BENCHMARK(BM_TableBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

/** One elastic contact (search, gap profile, force solve from a cold start). **/
void BM_ElasticContact(benchmark::State& state) {
  const WheelsetGeometry& g = standard();
  std::size_t k = 0;
  for (auto _ : state) {
    const ElasticContact c =
        g.calcElasticContact(static_cast<std::uint32_t>(k & 1u),
                             8e-3 * std::sin(0.7 * static_cast<double>(k)), 0.0, 1.2247e5);
    benchmark::DoNotOptimize(c);
    ++k;
  }
}
BENCHMARK(BM_ElasticContact)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
