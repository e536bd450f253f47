// The rules by which a sweep directory's point results are taken back
// (verify/src/sweep_files.hpp), on in-memory manifests: what a point is
// decides what its result may say.
#include <gtest/gtest.h>

#include "sweep_files.hpp"

using nlohmann::json;
using tbeam::verify::case_id;
using tbeam::verify::point_result_problem;

namespace {

const std::string kCaseText = "[load]\nv = 100\n";

json manifest(const std::string& what, const json& point) {
  return {{"what", what}, {"tbeam_id", "0123"}, {"points", json::array({point})}};
}

json result(const std::string& status, json exit_code, const json& out) {
  return {{"index", 0},         {"set", json::array()},
          {"status", status},   {"exit_code", exit_code},
          {"message", ""},      {"wall_seconds", 1.0},
          {"tbeam_id", "0123"}, {"case_id", case_id(kCaseText)},
          {"result", out}};
}

const json kPassed = {
    {"verdict", "pass"},
    {"pass", true},
    {"gate", {{"norm", "rel_max"}}},
    {"quantities", {{"Phi", {{"pass", true}, {"rel_max", 1e-4}, {"tol", 1e-2}}}}}};

}  // namespace

TEST(SweepFiles, AConsistentPassIsTaken) {
  const json point = {{"index", 0}, {"set", json::array()}, {"case", kCaseText}};
  EXPECT_EQ(point_result_problem(result("pass", 0, kPassed), manifest("verify", point), 0), "");
}

TEST(SweepFiles, APointRefusedWhenPlannedTakesOnlyBadInput) {
  const json point = {{"index", 0}, {"set", json::array()}, {"refused", {{"message", "x"}}}};
  EXPECT_NE(point_result_problem(result("pass", 0, kPassed), manifest("verify", point), 0)
                .find("refused when planned"),
            std::string::npos);
  EXPECT_EQ(
      point_result_problem(result("bad_input", nullptr, nullptr), manifest("verify", point), 0),
      "");
}

TEST(SweepFiles, AFemResultIsNotAVerifyPointsAndTheReverse) {
  const json point = {{"index", 0}, {"set", json::array()}, {"case", kCaseText}};
  const json fem_out = {{"dofs", 10}};
  EXPECT_NE(point_result_problem(result("ok", 0, fem_out), manifest("verify", point), 0)
                .find("--what verify"),
            std::string::npos);
  EXPECT_NE(point_result_problem(result("pass", 0, kPassed), manifest("fem", point), 0)
                .find("--what fem"),
            std::string::npos);
}

TEST(SweepFiles, AnotherBuildOrAQuantityAboveItsToleranceIsNotTaken) {
  const json point = {{"index", 0}, {"set", json::array()}, {"case", kCaseText}};
  json other = result("pass", 0, kPassed);
  other["tbeam_id"] = "4567";
  EXPECT_NE(point_result_problem(other, manifest("verify", point), 0).find("another tbeam build"),
            std::string::npos);
  json above = result("pass", 0, kPassed);
  above["result"]["quantities"]["Phi"]["rel_max"] = 0.5;  // flag says pass, the norm does not
  EXPECT_NE(point_result_problem(above, manifest("verify", point), 0).find("disagree"),
            std::string::npos);
}

// A fail beside a quantity that could not be judged is taken (its own verdict
// is cannot_judge, its flag false whatever its norm); a result that counts
// such a quantity as passed is not.
TEST(SweepFiles, AQuantityThatCannotBeJudgedNeverPasses) {
  const json point = {{"index", 0}, {"set", json::array()}, {"case", kCaseText}};
  json failed = result("fail", 1, kPassed);
  failed["result"]["verdict"] = "fail";
  failed["result"]["pass"] = false;
  failed["result"]["quantities"]["Phi"] = {
      {"pass", false}, {"verdict", "fail"}, {"rel_max", 2e-2}, {"tol", 1e-2}};
  failed["result"]["quantities"]["V"] = {
      {"pass", false}, {"verdict", "cannot_judge"}, {"rel_max", 1e-3}, {"tol", 1e-2}};
  EXPECT_EQ(point_result_problem(failed, manifest("verify", point), 0), "");
  json counted = failed;
  counted["result"]["quantities"]["V"]["pass"] = true;
  EXPECT_NE(point_result_problem(counted, manifest("verify", point), 0)
                .find("V passed though it could not be judged"),
            std::string::npos);
  json passed = result("pass", 0, kPassed);
  passed["result"]["quantities"]["V"] = failed["result"]["quantities"]["V"];
  EXPECT_NE(point_result_problem(passed, manifest("verify", point), 0).find("V passed though"),
            std::string::npos);
}
