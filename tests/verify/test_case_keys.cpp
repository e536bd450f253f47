// Every case key is declared once; the key reference is generated from the
// declarations; each declared range is enforced under the key's own name.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tbeam/compare/options.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/options.hpp"
#include "tbeam/verify/case_keys.hpp"
#include "tbeam/verify/resolved_case.hpp"

namespace {

using namespace tbeam;

const std::string kCase = std::string(TBEAM_SOURCE_DIR) + "/cases/uic60_paper.toml";

std::string field_of_error(const std::vector<std::string>& sets) {
  try {
    const auto rc = verify::resolve(kCase, sets);
    (void)verify::fem_options(rc.c);
    (void)verify::gate_options(rc.c);
    (void)verify::external_options(rc.c);
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST(CaseKeys, TheCommittedReferenceIsTheGeneratedOne) {
  std::ifstream in(std::string(TBEAM_SOURCE_DIR) + "/docs/case-files.md");
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), verify::case_keys_markdown())
      << "docs/case-files.md has drifted from the declarations: regenerate it with "
         "`tbeam keys --markdown > docs/case-files.md`";
}

TEST(CaseKeys, EachKeyIsDeclaredOnceWithHelpAndAnAllowedRange) {
  std::set<std::string> seen;
  for (const auto& k : verify::all_case_keys()) {
    EXPECT_TRUE(seen.insert(k.key).second) << k.key << " declared twice";
    EXPECT_FALSE(k.help.empty()) << k.key;
    if (k.kind != OptionKind::text) {
      EXPECT_FALSE(k.allowed.empty()) << k.key;
    }
    if (k.kind == OptionKind::choice) {
      EXPECT_GE(k.choices.size(), 2u) << k.key;
    }
  }
  // The contract: every key ever released is still declared (added to, never renamed).
  const char* released[] = {"case.name",
                            "case.description",
                            "case.tags",
                            "beam.E",
                            "beam.G",
                            "beam.nu",
                            "beam.A",
                            "beam.I",
                            "beam.kappa",
                            "beam.m",
                            "beam.J",
                            "beam.N",
                            "foundation.ks",
                            "foundation.xi",
                            "foundation.cd",
                            "load.F0",
                            "load.M0",
                            "load.v",
                            "load.omega",
                            "load.omega_ratio",
                            "analytic.formulation",
                            "fem.length",
                            "fem.h",
                            "fem.absorb_length",
                            "fem.absorb_strength",
                            "fem.integrator",
                            "fem.ida_linear_solver",
                            "fem.rtol",
                            "fem.atol",
                            "fem.dt",
                            "fem.rho_inf",
                            "fem.travel",
                            "fem.ramp",
                            "fem.periods",
                            "fem.work_limit",
                            "fem.samples_per_period",
                            "fem.x1_min",
                            "fem.x1_max",
                            "fem.dx1",
                            "fem.defect",
                            "compare.tol_Phi",
                            "compare.tol_Psi",
                            "compare.tol_M",
                            "compare.tol_V",
                            "compare.norm",
                            "compare.window",
                            "compare.exclude_elements",
                            "compare.x_start",
                            "compare.periods",
                            "compare.t_min",
                            "fem.elements_per_wave",
                            "fem.wave_filter",
                            "fem.domain",
                            "fem.coarse_factor",
                            "fem.element_order",
                            "compare.quantities"};
  for (const char* key : released) EXPECT_EQ(seen.count(key), 1u) << key << " is gone";
}

// Each module key's declared range is enforced, and the error names the key:
// a value far outside (±1e300, a fraction for an integer, an unknown name).
TEST(CaseKeys, EveryModuleKeyRefusesAValueOutsideItsRangeNamingIt) {
  for (const auto& k : verify::module_keys()) {
    if (k.kind == OptionKind::choice) {
      EXPECT_EQ(field_of_error({k.key + "=\"no_such_choice\""}), k.key);
      // every name accepted (N and M0 made non-zero: fem.defect_input refuses
      // an input that is 0, which has no relative error)
      for (const auto& name : k.choices)
        EXPECT_EQ(field_of_error({k.key + "=\"" + name + "\"", "beam.N=1e5", "load.M0=100"}), "")
            << k.key << " = " << name;
      continue;
    }
    if (k.kind == OptionKind::text) {  // a list of names (compare.quantities)
      ASSERT_GE(k.choices.size(), 2u) << k.key;
      EXPECT_EQ(field_of_error({k.key + "=\"no_such_name\""}), k.key);
      EXPECT_EQ(field_of_error({k.key + "=\"\""}), k.key);
      EXPECT_EQ(field_of_error({k.key + "=\"" + k.choices[0] + "," + k.choices[0] + "\""}), k.key);
      EXPECT_EQ(field_of_error({k.key + "=1"}), k.key);
      std::string all;
      for (const auto& name : k.choices) {
        EXPECT_EQ(field_of_error({k.key + "=\"" + name + "\""}), "") << k.key << " = " << name;
        all += (all.empty() ? "" : ", ") + name;
      }
      EXPECT_EQ(field_of_error({k.key + "=\"" + all + "\""}), "") << k.key << " = " << all;
      continue;
    }
    if (k.kind == OptionKind::integer) {
      EXPECT_EQ(field_of_error({k.key + "=2.5"}), k.key);
      EXPECT_EQ(field_of_error({k.key + "=100000"}), k.key);
      continue;
    }
    if (k.allowed == "(-inf, inf)") continue;  // compare.x_start: any finite position
    const bool low = field_of_error({k.key + "=-1e300"}) == k.key;
    const bool high = field_of_error({k.key + "=1e300"}) == k.key;
    EXPECT_TRUE(low || high) << k.key << " accepted both -1e300 and 1e300";
  }
}

// A declared default is the value the module uses: setting each key to its
// stated default changes no declared field of the options the run gets (every
// field of each module's table, compared through the table: a field added to
// a table is compared without this test naming it).
TEST(CaseKeys, TheStatedDefaultIsTheDefault) {
  const auto base = verify::resolve(kCase, {});
  const auto fields = [](const verify::ResolvedCase& rc) {
    auto o = verify::fem_options(rc.c);
    std::vector<std::string> d = fem::options_table().differences(o);
    for (auto& g : compare::gate_options_table().differences(verify::gate_options(rc.c)))
      d.push_back(g);
    for (auto& e : compare::external_options_table().differences(verify::external_options(rc.c)))
      d.push_back(e);
    return d;
  };
  const auto plain = fields(base);
  int checked = 0;
  for (const auto& k : verify::module_keys()) {
    // A stated value is the whole default text, or a value and what it means
    // ("0 (automatic: …)"); any other text says how the module chooses it.
    const std::string& text = k.default_text;
    const std::string value = text.substr(0, text.find(' '));
    const std::string rest = text.substr(value.size());
    const bool numeric = k.kind == OptionKind::number || k.kind == OptionKind::integer;
    char* end = nullptr;
    std::strtod(value.c_str(), &end);
    if (numeric && (value.empty() || *end != '\0')) continue;  // chosen from the case
    if (!rest.empty() && rest.rfind(" (automatic", 0) != 0) continue;
    const auto rc = verify::resolve(kCase, {k.key + "=" + value});
    auto now = fields(rc);
    // An integrator's own key, given, chooses that integrator under "auto"
    // (AutoIntegratorFollowsTheKeysGiven): by design, not a changed default.
    for (const char* own : keys::kIdaOnlyKeys)
      if (k.key == own) {
        EXPECT_EQ(verify::fem_options(rc.c).integrator, fem::Integrator::ida) << k.key;
        now.erase(
            std::remove_if(now.begin(), now.end(),
                           [](const std::string& d) { return d.rfind("fem.integrator", 0) == 0; }),
            now.end());
      }
    EXPECT_EQ(now, plain) << k.key << " = " << value;
    ++checked;
  }
  EXPECT_GE(checked, 16);
}

// The edges of a few declared ranges: closed ends accepted, open ends and
// just outside refused.
TEST(CaseKeys, RangeEdges) {
  EXPECT_EQ(field_of_error({"fem.rtol=1e-12"}), "");
  EXPECT_EQ(field_of_error({"fem.rtol=1"}), "fem.rtol");  // [1e-12, 1)
  EXPECT_EQ(field_of_error({"fem.samples_per_period=8"}), "");
  EXPECT_EQ(field_of_error({"fem.samples_per_period=0"}), "");  // automatic
  EXPECT_EQ(field_of_error({"fem.samples_per_period=7"}), "fem.samples_per_period");
  EXPECT_EQ(field_of_error({"compare.tol_V=1"}), "");
  EXPECT_EQ(field_of_error({"compare.tol_V=1.0000001"}), "compare.tol_V");
  EXPECT_EQ(field_of_error({"compare.periods=0"}), "compare.periods");  // 0 is the default only
  EXPECT_EQ(field_of_error({"fem.x1_min=0.5"}), "fem.x1_min");
  EXPECT_EQ(field_of_error({"fem.rho_inf=0"}), "");
}

// compare.quantities: the names of the quantities judged, in any order, each
// once; a refusal names the key and every allowed name.
TEST(CaseKeys, TheQuantitiesJudgedAreAListOfTheirNames) {
  const auto judged = [](const std::string& value) {
    return verify::gate_options(verify::resolve(kCase, {"compare.quantities=" + value}).c).judged;
  };
  EXPECT_EQ(judged("Phi"), (std::array<bool, 4>{true, false, false, false}));
  EXPECT_EQ(judged("V, Phi"), (std::array<bool, 4>{true, false, false, true}));
  EXPECT_EQ(verify::gate_options(verify::resolve(kCase, {}).c).judged,
            (std::array<bool, 4>{true, true, true, true}));
  try {
    (void)judged("Phi,Mx");
    ADD_FAILURE() << "accepted Mx";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "compare.quantities");
    EXPECT_NE(std::string(e.what()).find("'Mx' is not one of the names"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("\"Phi\", \"Psi\", \"M\", \"V\""), std::string::npos)
        << e.what();
  }
}

// fem.integrator = "auto" never leaves a setting the user gave unused.
TEST(CaseKeys, AutoIntegratorFollowsTheKeysGiven) {
  auto integrator = [](const std::vector<std::string>& sets) {
    return verify::fem_options(verify::resolve(kCase, sets).c).integrator;
  };
  EXPECT_EQ(integrator({}), fem::Integrator::automatic);  // chosen by the planner
  EXPECT_EQ(integrator({"fem.rtol=1e-6"}), fem::Integrator::ida);
  EXPECT_EQ(integrator({"fem.ida_linear_solver=full"}), fem::Integrator::ida);
  EXPECT_EQ(integrator({"fem.integrator=newmark", "fem.rtol=1e-6"}), fem::Integrator::newmark);
  EXPECT_EQ(field_of_error({"fem.rtol=1e-6", "fem.rho_inf=0.5"}), "fem.integrator");
  // The planner: Newmark, unless an IDA key was given.
  const auto plan_of = [&](const std::vector<std::string>& sets) {
    const auto r = verify::resolve(kCase, sets);
    return fem::plan(r.c.model, r.load, verify::fem_options(r.c)).integrator;
  };
  EXPECT_EQ(plan_of({}), fem::Integrator::newmark);
  EXPECT_EQ(plan_of({"load.omega_ratio=4"}), fem::Integrator::newmark);
  EXPECT_EQ(plan_of({"fem.dt=2e-5"}), fem::Integrator::newmark);
  EXPECT_EQ(plan_of({"fem.rtol=1e-6"}), fem::Integrator::ida);
}

TEST(CaseKeys, EveryBundledCaseResolves) {
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(TBEAM_SOURCE_DIR) + "/cases")) {
    if (e.path().extension() != ".toml") continue;
    const auto rc = verify::resolve(e.path().string(), {});
    (void)verify::fem_options(rc.c);
    (void)verify::gate_options(rc.c);
    EXPECT_EQ(rc.c.model.E, 2e11) << e.path();
    ++n;
  }
  EXPECT_GE(n, 8);
}
