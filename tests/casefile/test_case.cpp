#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <variant>

#include "tbeam/casefile/case.hpp"
#include "tbeam/core/error.hpp"

namespace {

const char* kMinimal = R"(
[beam]
E = 2.0e11
G = 7.69e10
A = 7.686e-3
I = 3.06e-5
kappa = 0.2
m = 60.34
J = 0.241
[foundation]
ks = 1.6e7
xi = 0.1
[load]
F0 = -1.0e4
v = 200
omega = 0
)";

/// Stand-ins for the modules' declarations (casefile knows none of them).
const std::vector<tbeam::OptionInfo> kModuleKeys = [] {
  using tbeam::OptionKind;
  std::vector<tbeam::OptionInfo> keys = {
      tbeam::option_info("fem.h", OptionKind::number, "m", "element size", "(0, inf)", "auto"),
      tbeam::option_info("fem.rtol", OptionKind::number, "", "IDA rtol", "[1e-12, 1)", "1e-5"),
      tbeam::option_info("fem.integrator", OptionKind::choice, "", "integrator",
                         "\"ida\", \"newmark\"", "\"ida\"")};
  keys.back().choices = {"ida", "newmark"};
  return keys;
}();

tbeam::Case parse(const std::string& text, const std::vector<std::string>& sets = {}) {
  return tbeam::parse_case(text, kModuleKeys, sets);
}

std::string field_of_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse(text, sets);
  } catch (const tbeam::InputError& e) {
    return e.field();
  }
  return "";
}

std::string without_line(const std::string& text, const std::string& key) {
  return std::regex_replace(text, std::regex("\n" + key + " = [^\n]*"), "");
}

}  // namespace

TEST(Case, MinimalCaseAndDefaults) {
  const auto c = parse(kMinimal);
  EXPECT_EQ(c.model.N, 0.0);
  EXPECT_EQ(c.load.M0, 0.0);
  EXPECT_EQ(c.formulation, tbeam::Formulation::corrected);
  EXPECT_DOUBLE_EQ(c.model.xi(), 0.1);
  EXPECT_FALSE(c.has_omega_ratio());
  EXPECT_EQ(c.load.v, 200.0);  // integer accepted as a number
}

TEST(Case, DerivedGAndJ) {
  std::string text = without_line(without_line(kMinimal, "G"), "J");
  text = std::regex_replace(text, std::regex("kappa = 0.2"), "kappa = 0.2\nnu = 0.3");
  const auto c = parse(text);
  EXPECT_DOUBLE_EQ(c.model.G, 2.0e11 / 2.6);
  EXPECT_DOUBLE_EQ(c.model.J, 60.34 * 3.06e-5 / 7.686e-3);
}

TEST(Case, EachRequiredKeyMissingIsNamed) {
  for (const char* key : {"E", "A", "I", "kappa", "m", "ks", "F0", "v"}) {
    const std::string f = field_of_error(without_line(kMinimal, key));
    EXPECT_NE(f.find(std::string(".") + key), std::string::npos) << key << " -> " << f;
  }
  EXPECT_EQ(field_of_error(without_line(kMinimal, "G")), "beam.G");          // G or nu
  EXPECT_EQ(field_of_error(without_line(kMinimal, "xi")), "foundation.xi");  // xi or cd
  EXPECT_EQ(field_of_error(without_line(kMinimal, "omega")), "load.omega");  // omega or omega_ratio
}

TEST(Case, ExclusivePairsAreEnforced) {
  EXPECT_EQ(field_of_error(std::string(kMinimal) + "\n", {}), "");
  std::string both = std::regex_replace(kMinimal, std::regex("xi = 0.1"), "xi = 0.1\ncd = 100.0");
  EXPECT_EQ(field_of_error(both), "foundation.xi");
  // --set of the other key of a pair replaces the file's choice.
  const auto c = parse(kMinimal, {"foundation.cd=100"});
  EXPECT_EQ(c.model.cd, 100.0);
}

TEST(Case, UnknownKeysTypesAndRanges) {
  EXPECT_EQ(field_of_error(std::string(kMinimal) + "\n[fem]\nlenght = 3\n"), "fem.lenght");
  EXPECT_EQ(field_of_error(std::string(kMinimal) + "\n[fem]\nh = \"fine\"\n"), "fem.h");
  EXPECT_EQ(field_of_error(kMinimal, {"beam.Ee=1"}), "beam.Ee");
  EXPECT_EQ(field_of_error(kMinimal, {"load.v=fast"}), "load.v");                // type
  EXPECT_EQ(field_of_error(kMinimal, {"foundation.ks=-1e7"}), "foundation.ks");  // range
  EXPECT_EQ(field_of_error(kMinimal, {"foundation.xi=-0.1"}), "foundation.xi");
  EXPECT_EQ(field_of_error(kMinimal, {"load.v=1400"}), "load.v");  // >= shear-wave speed 1399.67
  EXPECT_EQ(field_of_error(kMinimal, {"analytic.formulation=printed"}), "analytic.formulation");
  EXPECT_EQ(field_of_error(kMinimal, {"noequals"}), "--set");
  EXPECT_EQ(field_of_error("[beam\nE = 1"), "<string>");  // TOML syntax
}

TEST(Case, FemSectionIsPassedThroughTyped) {
  const auto c = parse(std::string(kMinimal) + "\n[fem]\nh = 0.05\nintegrator = \"newmark\"\n",
                       {"fem.rtol=1e-6"});
  EXPECT_EQ(std::get<double>(c.options.at("fem.h")), 0.05);
  EXPECT_EQ(std::get<double>(c.options.at("fem.rtol")), 1e-6);
  EXPECT_EQ(std::get<std::string>(c.options.at("fem.integrator")), "newmark");
  // a module key's type is checked here, its range by the module
  EXPECT_EQ(field_of_error(kMinimal, {"fem.h=\"fine\""}), "fem.h");
  EXPECT_EQ(field_of_error(kMinimal, {"fem.integrator=3"}), "fem.integrator");
  EXPECT_EQ(field_of_error(kMinimal, {"fem.nonsense=3"}), "fem.nonsense");
}

TEST(Case, AKeyDeclaredTwiceIsAProgrammingError) {
  auto twice = kModuleKeys;
  twice.push_back(kModuleKeys.front());
  EXPECT_THROW(tbeam::parse_case(kMinimal, twice), std::logic_error);
  auto own = kModuleKeys;
  own.push_back(tbeam::option_info("beam.E", tbeam::OptionKind::number, "", "", "", ""));
  EXPECT_THROW(tbeam::parse_case(kMinimal, own), std::logic_error);
}

TEST(Case, OverridesApplyInOrderAndBareWordsAreStrings) {
  const auto c = parse(kMinimal, {"load.v=100", "load.v=150.5", "analytic.formulation=paper"});
  EXPECT_EQ(c.load.v, 150.5);
  EXPECT_EQ(c.formulation, tbeam::Formulation::paper);
}

TEST(Case, ErrorMessageGivesTheAllowedRange) {
  try {
    parse(kMinimal, {"foundation.ks=-1"});
    FAIL();
  } catch (const tbeam::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed range"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, FuzzFindingsAreInputErrorsNotCrashes) {
  // Found by tests/fuzz/fuzz_case (all of tests/fuzz/regressions/case is replayed here):
  // toml11 3.7.1 reads out of bounds on some invalid UTF-8 inside a literal string; the case text
  // is checked first.
  for (const auto& e : std::filesystem::directory_iterator(std::string(TBEAM_SOURCE_DIR) +
                                                           "/tests/fuzz/regressions/case")) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_THROW(parse(ss.str()), tbeam::InputError) << e.path();  // every finding
  }
  try {
    parse("[beam]\nE = 2e11\n[case]\nname = 'a\xC0\xAF'\n");
    FAIL();
  } catch (const tbeam::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 4: not valid UTF-8"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("[beam]\nE = 2e11\n", {"case.name='\xED\xA0\x80'"}),
               tbeam::InputError);  // a surrogate in an override
}

TEST(CaseFile, AnEmptyTopLevelKeyIsNamed) {
  // Found by tests/fuzz/fuzz_case: `""=1` gave an InputError naming no field.
  try {
    parse("\"\"=1\n");
    FAIL();
  } catch (const tbeam::InputError& e) {
    EXPECT_EQ(e.field(), "\"\"");
  }
}

// The train keys (core/train.hpp): lists in the file and in --set, each
// echoed exactly; bad lists and combinations name their key.
TEST(Case, TrainKeysReadAsListsAndEcho) {
  const std::string text = std::string(kMinimal) + "offsets = [0, -2.5]\nscales = [1, 0.5]\n";
  const auto c = parse(text);
  ASSERT_EQ(c.train.loads.size(), 2u);
  EXPECT_EQ(c.train.loads[1].offset, -2.5);
  EXPECT_EQ(c.train.loads[1].scale, 0.5);
  EXPECT_EQ(c.train.loads[1].phase, 0.0);
  bool echoed = false;
  for (const auto& line : c.resolved) echoed |= line == "load.offsets = [0, -2.5]";
  EXPECT_TRUE(echoed);
  const auto s = parse(kMinimal, {"load.offsets=[0, -17.5]", "load.phases=[0, 0.25]"});
  ASSERT_EQ(s.train.loads.size(), 2u);
  EXPECT_EQ(s.train.loads[1].phase, 0.25);
  EXPECT_TRUE(parse(kMinimal, {"load.offsets=[0]"}).train.single());
  EXPECT_TRUE(parse(kMinimal).train.single());
  const auto irr = parse(kMinimal, {"load.offsets=[0, -2.5]", "load.phase_rule=\"irregularity\""});
  EXPECT_TRUE(irr.irregularity_phases);
}

TEST(Case, BadTrainKeysAreNamed) {
  EXPECT_EQ(field_of_error(kMinimal, {"load.offsets=2.5"}), "load.offsets");  // not a list
  EXPECT_EQ(field_of_error(kMinimal, {"load.offsets=[0, \"a\"]"}), "load.offsets");
  EXPECT_EQ(field_of_error(kMinimal, {"load.offsets=[0, 0]"}), "load.offsets");  // coincident
  EXPECT_EQ(field_of_error(kMinimal, {"load.offsets=[0, -2.5]", "load.scales=[1]"}), "load.scales");
  EXPECT_EQ(field_of_error(kMinimal, {"load.scales=[2]"}), "load.scales");  // no offsets
  EXPECT_EQ(field_of_error(kMinimal, {"load.phase_rule=\"irregularity\""}), "load.phase_rule");
  EXPECT_EQ(field_of_error(kMinimal, {"load.offsets=[0, -2.5]", "load.phases=[0, 1]",
                                      "load.phase_rule=\"irregularity\""}),
            "load.phases");
  EXPECT_EQ(field_of_error(kMinimal, {"load.offsets=[0, -2.5]", "load.phase_rule=\"wavy\""}),
            "load.phase_rule");
  EXPECT_EQ(field_of_error(kMinimal, {"load.offsets=[0, -2.5]", "load.phase_rule=\"irregularity\"",
                                      "load.v=0"}),
            "load.phase_rule");
}
