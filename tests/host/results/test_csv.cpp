// The CSV tables' number format is printf's %.10g, byte for byte: results files written by
// one polywear build compare equal to another's (the kill-and-resume test, users' diffs).
// A regression guard of the formatting, against the C library's printf as the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "results/results_dir.h"

namespace polywear {
namespace {

TEST(CsvTable, NumbersAreWrittenAsPrintfG10) {
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.5,
                           1e-300,
                           1.7976931348623157e308,
                           4.9e-324,
                           0.1,
                           123456789012.0,
                           1234567890.0,
                           9.9999999995,
                           9.99999999949,
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(-10.0, 10.0);
  std::uniform_int_distribution<int> ex(-40, 40);
  for (int i = 0; i < 20000; ++i) v.push_back(mant(rng) * std::pow(10.0, ex(rng)));
  CsvTable t;
  t.add("x", v);
  std::string expected = "x\n";
  char buf[64];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, "%.10g", x);
    expected += buf;
    expected += '\n';
  }
  EXPECT_EQ(t.csv(), expected);
}

}  // namespace
}  // namespace polywear
