// An in-memory history (interop/history_arrays.hpp): the CSV reader's
// history from the same rows, and its rules, each error naming its column.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "tbeam/core/error.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/interop/history_arrays.hpp"

using namespace tbeam;
using namespace tbeam::interop;

namespace {

HistoryArrays rows() {
  HistoryArrays a;
  a.x_start = 1.5;
  // two times, nodes out of order as a code may write them
  a.t = {0.1, 0.1, 0.0, 0.0, 0.1};
  a.x = {2.0, 1.0, 1.0, 2.0, 3.0};
  a.w = {-1e-5, -2e-5, 3e-6, 4e-6, 5e-6};
  a.theta = {1e-6, 2e-6, 3e-6, 4e-6, 5e-6};
  return a;
}

void expect_key(const HistoryArrays& a, const std::string& key) {
  try {
    history_from_arrays(a, "history");
    FAIL() << "accepted; expected an InputError of " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), key) << e.what();
  }
}

}  // namespace

TEST(HistoryArrays, AreTheCsvReadersHistoryOfTheSameRows) {
  const HistoryArrays a = rows();
  std::ostringstream csv;
  csv << "# tbeam-fe-history 1\n# x_start = 1.5\nt,x,w,theta\n";
  for (std::size_t i = 0; i < a.t.size(); ++i)  // shortest round-trip text
    csv << format_exact(a.t[i]) << ',' << format_exact(a.x[i]) << ',' << format_exact(a.w[i]) << ','
        << format_exact(a.theta[i]) << '\n';
  std::istringstream in(csv.str());
  const ExternalHistory f = read_external_history(in, "mem.csv");
  const ExternalHistory m = history_from_arrays(a, "history");
  EXPECT_EQ(m.x_start, f.x_start);
  EXPECT_EQ(m.times, f.times);
  EXPECT_EQ(m.x, f.x);
  EXPECT_EQ(m.w, f.w);
  EXPECT_EQ(m.theta, f.theta);
  EXPECT_EQ(m.has_theta, f.has_theta);
  EXPECT_FALSE(m.has_M);
  EXPECT_EQ(m.times, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(m.x[1], (std::vector<double>{1.0, 2.0, 3.0}));  // sorted by x at each time
}

TEST(HistoryArrays, KeepTheReadersRulesNamingTheColumn) {
  HistoryArrays a = rows();
  a.x_start = std::nan("");
  expect_key(a, "history.x_start");
  a = rows();
  a.w[3] = INFINITY;
  expect_key(a, "history.w");
  a = rows();
  a.M = {1.0};  // given, but not one per row
  expect_key(a, "history.M");
  a = rows();
  a.x.pop_back();
  expect_key(a, "history.x");
  a = rows();
  a.x[1] = 2.0;  // node 2 twice at t = 0.1
  expect_key(a, "history.x");
  a = rows();
  a.h = 0.0;
  expect_key(a, "history.h");
  a = rows();
  a.t.clear(), a.x.clear(), a.w.clear(), a.theta.clear();
  expect_key(a, "history.t");
}
