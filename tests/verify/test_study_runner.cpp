// Convergence studies as a library (verify/study_runner.hpp, study_emit.hpp):
// the values asked for, the options of each run, the runs in parallel with
// their warnings handed to the caller, and an emitted study read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "input_errors.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/verify/study_emit.hpp"
#include "tbeam/verify/study_runner.hpp"
#include "tbeam/verify/verification.hpp"

using namespace tbeam;
using namespace tbeam::verify;
namespace fs = std::filesystem;

namespace {

ResolvedCase bundled(const std::string& name, const std::vector<std::string>& sets = {}) {
  return resolve(std::string(TBEAM_SOURCE_DIR) + "/cases/" + name + ".toml", sets);
}

using test::field_of;

}  // namespace

TEST(StudyRunner, TheValuesAreOneListOfDistinctPositiveValues) {
  const StudyValues s = study_values("", "1e-5,1e-6:1e-6:1", "");
  EXPECT_EQ(s.param, StudyParameter::rtol);
  EXPECT_EQ(s.values, (std::vector<double>{1e-5, 1e-6}));
  EXPECT_EQ(study_values("0.32,0.16,0.08", "", "").values.size(), 3u);
  EXPECT_EQ(field_of([] { study_values("0.1,0.2", "1e-6,1e-7", ""); }), "--h");
  EXPECT_EQ(field_of([] { study_values("", "", "1e-4"); }), "--dt");           // one value
  EXPECT_EQ(field_of([] { study_values("0.1,-0.2", "", ""); }), "--h");        // not > 0
  EXPECT_EQ(field_of([] { study_values("0.1,0.1", "", ""); }), "--h");         // repeated
  EXPECT_EQ(field_of([] { study_values("0.01:0.65:0.01", "", ""); }), "--h");  // 65 runs
}

TEST(StudyRunner, EachParameterRunsTheIntegratorItBelongsTo) {
  fem::FemOptions base;
  base.integrator = fem::Integrator::automatic;
  const auto h = study_run_options(base, StudyParameter::h, 0.05);
  EXPECT_EQ(h.h, 0.05);
  EXPECT_EQ(h.integrator, fem::Integrator::automatic);
  const auto rtol = study_run_options(base, StudyParameter::rtol, 1e-7);
  EXPECT_EQ(rtol.rtol, 1e-7);
  EXPECT_EQ(rtol.integrator, fem::Integrator::ida);
  const auto dt = study_run_options(base, StudyParameter::dt, 1e-5);
  EXPECT_EQ(dt.dt, 1e-5);
  EXPECT_EQ(dt.integrator, fem::Integrator::newmark);
}

TEST(StudyRunner, StepsThatRoundToOneAreRefused) {
  const ResolvedCase rc = bundled("uic60_paper");
  EXPECT_EQ(field_of([&] {
              check_effective_steps(rc, {StudyParameter::dt, {2e-5, 1.9e-5}});
            }),
            "--dt");
  EXPECT_NO_THROW(check_effective_steps(rc, {StudyParameter::dt, {2e-4, 1e-4}}));
}

TEST(StudyRunner, RunsInParallelHandTheirWarningsToTheCallerInRunOrder) {
  // Coarse meshes plan with a warning naming their h (fewer than 10 elements per wave).
  const ResolvedCase rc = bundled("uic60_paper");
  std::vector<std::string> warnings;
  std::vector<std::thread::id> threads;
  const auto rows =
      run_study(rc, {StudyParameter::h, {0.9, 0.6}}, 2, [&](const std::vector<std::string>& w) {
        warnings.insert(warnings.end(), w.begin(), w.end());
        threads.push_back(std::this_thread::get_id());
      });
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].param, 0.9);
  EXPECT_EQ(rows[1].param, 0.6);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("fem.h = 0.9 m"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("fem.h = 0.6 m"), std::string::npos) << warnings[1];
  for (const auto& id : threads) EXPECT_EQ(id, std::this_thread::get_id());
}

TEST(StudyRunner, ARunThatCannotBeJudgedEndsTheStudyNamingItsValue) {
  const ResolvedCase rc = bundled("uic60_paper", {"load.F0=0"});
  try {
    run_study(rc, {StudyParameter::h, {0.2, 0.1}}, 1);
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("the run with h = 0.2 cannot be judged"),
              std::string::npos)
        << e.what();
  }
}

TEST(StudyEmit, AnEmittedStudyIsCollectedOnlyWithEachRunsOwnResult) {
  const fs::path dir = fs::temp_directory_path() / "tbeam_test_study_emit";
  fs::remove_all(dir);
  const ResolvedCase rc = bundled("uic60_constant_load");
  const auto e = emit_study(rc, {StudyParameter::h, {0.32, 0.16}}, dir.string());
  EXPECT_EQ(e.runs, 2u);
  for (const auto& f : emitted_study_files(2)) EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  // Without results: every run jobs.txt lists is missing.
  EXPECT_EQ(field_of([&] { collect_study(dir.string(), {}, StudyParameter::h); }), "DIR");
  // run_01's own result, and a result of h = 0.16 where run_00 (h = 0.32) was
  // emitted: the stale one is refused.
  const ResolvedCase fine =
      resolve(std::string(TBEAM_SOURCE_DIR) + "/cases/uic60_constant_load.toml", {"fem.h=0.16"});
  const std::string text = dump_exact(verify_json(fine, run_verify(fine)), 1);
  for (const char* name : {"run_00.json", "run_01.json"}) std::ofstream(dir / name) << text;
  const auto files = study_result_files(dir.string());
  ASSERT_EQ(files.size(), 2u);
  try {
    collect_study(dir.string(), files, StudyParameter::h);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("emitted with 0.32"), std::string::npos) << err.what();
  }
  fs::remove_all(dir);
}

TEST(StudyEmit, AnEmittedCaseNamesItsValueAndIntegrator) {
  const ResolvedCase rc = bundled("uic60_constant_load");
  const std::string text = emit_case(rc, StudyParameter::dt, 1e-4);
  EXPECT_EQ(text.rfind("# generated by tbeam converge from ", 0), 0u);
  EXPECT_NE(text.find("; fem.dt = 0.0001\n"), std::string::npos);
  EXPECT_NE(text.find("integrator = \"newmark\""), std::string::npos);
  const ResolvedCase back = resolve_text(text, {}, "emitted");
  EXPECT_EQ(fem_options(back.c).dt, 1e-4);
  EXPECT_EQ(fem_options(back.c).integrator, fem::Integrator::newmark);
}
