// The enums with one name table each: every name reads back to its value,
// and the exit codes are the numbers the help text and docs/sweeps.md state.
#include <gtest/gtest.h>

#include <set>

#include "tbeam/core/error.hpp"
#include "tbeam/core/formulation.hpp"
#include "tbeam/verify/closed_form.hpp"
#include "tbeam/verify/exit_code.hpp"
#include "tbeam/verify/sweep_status.hpp"
#include "tbeam/verify/verification.hpp"

using namespace tbeam;
using namespace tbeam::verify;

namespace {

/// Names distinct, each one's value named by it.
template <class E, std::size_t N>
void expect_round_trip(const Choice<E> (&table)[N]) {
  std::set<std::string> names;
  for (const auto& c : table) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
    EXPECT_STREQ(choice_name(table, c.value), c.name);
    EXPECT_EQ(find_choice(table, c.name), c.value) << c.name;
    EXPECT_EQ(choice_value(table, c.name, "field"), c.value) << c.name;
  }
  EXPECT_FALSE(find_choice(table, "no such name"));
}

}  // namespace

TEST(Enums, EveryNameReadsBackToItsValue) {
  expect_round_trip(kFormulations);
  expect_round_trip(kSweepStatuses);
  expect_round_trip(kExitCodes);
  expect_round_trip(kResponseMethods);
  expect_round_trip(kStiffnessParts);
}

TEST(Enums, AFormulationNotInTheTableIsRefusedNamingTheKey) {
  EXPECT_EQ(parse_formulation("paper"), Formulation::paper);
  try {
    parse_formulation("printed");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "analytic.formulation");
    EXPECT_NE(std::string(e.what()).find("\"corrected\", \"paper\""), std::string::npos);
  }
}

TEST(Enums, ExitCodesAreTheDocumentedNumbers) {
  EXPECT_EQ(code(ExitCode::ok), 0);
  EXPECT_EQ(code(ExitCode::gate_failed), 1);
  EXPECT_EQ(code(ExitCode::bad_input), 2);
  EXPECT_EQ(code(ExitCode::cannot_judge), 3);
  EXPECT_EQ(code(ExitCode::io_error), 4);
  EXPECT_EQ(code(ExitCode::interrupted), 130);
  for (const auto& c : kExitCodes) EXPECT_EQ(exit_code_of(code(c.value)), c.value);
  EXPECT_FALSE(exit_code_of(127));  // a shell's "not found": not one of tbeam's
  EXPECT_FALSE(exit_code_of(-1));
}

TEST(Enums, AVerdictMapsToItsExitCode) {
  VerifyRun r;
  r.v.gate.verdict = compare::Verdict::pass;
  EXPECT_EQ(exit_code(r), ExitCode::ok);
  r.v.gate.verdict = compare::Verdict::fail;
  EXPECT_EQ(exit_code(r), ExitCode::gate_failed);
  r.v.gate.verdict = compare::Verdict::cannot_judge;
  EXPECT_EQ(exit_code(r), ExitCode::cannot_judge);
}

TEST(Enums, OnlyTheStatusesOfAFinishedPointAreRecorded) {
  for (const auto& c : kSweepStatuses) {
    const bool transient = c.value == SweepStatus::not_run || c.value == SweepStatus::interrupted ||
                           c.value == SweepStatus::busy;
    EXPECT_EQ(recorded(c.value), !transient) << c.name;
  }
  EXPECT_TRUE(good(SweepStatus::pass));
  EXPECT_TRUE(good(SweepStatus::ok));
  EXPECT_FALSE(good(SweepStatus::fail));
  EXPECT_TRUE(retried(SweepStatus::timed_out));
  EXPECT_FALSE(retried(SweepStatus::fail));
}
