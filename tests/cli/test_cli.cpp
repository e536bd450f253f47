// End-to-end tests of the tbeam executable: CSV contracts, exit codes, bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

#include "cli_run.hpp"

using namespace tbeam_test;

TEST(Cli, VersionAndHelpOnEverySubcommand) {
  const auto v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("tbeam "), std::string::npos);
  for (const char* sub : {"summary", "response", "stiffness", "critical", "resonance", "fem",
                          "verify", "converge", "collect", "figures"}) {
    const auto h = run(std::string(sub) + " --help");
    EXPECT_EQ(h.code, 0) << sub;
    if (std::string(sub) != "collect") {
      EXPECT_NE(h.out.find("--set"), std::string::npos) << sub;
    }
  }
}

TEST(Cli, ResponseCsvContract) {
  const auto r = run("response " + kCase + " --x1 -1:1:0.5 --csv -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = csv(r.out);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "x1,Phi_re,Phi_im,Psi_re,Psi_im,M_re,M_im,V_re,V_im");
  EXPECT_EQ(rows[3][0], "0");
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i].size(), 9u);
}

TEST(Cli, WavenumberMethodAgreesWithClosedForm) {
  const auto a = csv(run("response " + kCase + " --x1 -5:5:1 --csv -").out);
  const auto b = csv(run("response " + kCase + " --x1 -5:5:1 --method wavenumber --csv -").out);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0, scale = 0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(std::stod(a[i][1]) - std::stod(b[i][1])));
    scale = std::max(scale, std::abs(std::stod(b[i][1])));
  }
  EXPECT_LT(worst / scale, 1e-8);  // the suite's closed-form/independent bar
}

TEST(Cli, StiffnessCriticalResonanceContracts) {
  const auto s = run("stiffness " + kCase + " --v 0:100:50 --csv -");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(s.out.substr(0, s.out.find('\n')),
            "v,K11_re,K11_im,K12_re,K12_im,K21_re,K21_im,K22_re,K22_im,det_re,det_im");
  EXPECT_EQ(csv(s.out).size(), 4u);
  // K = K⁺ + K⁻ (eq 23) row by row from --part plus/minus.
  const auto tot = csv(s.out),
             plus = csv(run("stiffness " + kCase + " --v 0:100:50 --part plus --csv -").out),
             minus = csv(run("stiffness " + kCase + " --v 0:100:50 --part minus --csv -").out);
  ASSERT_EQ(plus.size(), 4u);
  ASSERT_EQ(minus.size(), 4u);
  for (std::size_t i = 1; i < 4; ++i)
    for (std::size_t c = 1; c <= 8; ++c)
      EXPECT_NEAR(
          std::stod(plus[i][c]) + std::stod(minus[i][c]), std::stod(tot[i][c]),
          1e-12 * (std::abs(std::stod(plus[i][c])) + std::abs(std::stod(minus[i][c])) + 1.0));
  const auto c = csv(run("critical " + kCase + " --omega 0:400:400 --csv -").out);
  ASSERT_EQ(c.size(), 4u);  // header, one row at ω = 0, two at ω = 400
  EXPECT_EQ(c[0], (std::vector<std::string>{"omega", "vcr"}));
  EXPECT_NEAR(std::stod(c[1][1]), 558.93, 0.01);
  EXPECT_NEAR(std::stod(c[2][1]), 189.77, 0.01);
  EXPECT_LT(std::stod(c[2][1]), std::stod(c[3][1]));  // ascending
  const auto r = csv(run("resonance " + kCase + " --v 200 --omega-max 5000 --csv -").out);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], (std::vector<std::string>{"v", "omega_r"}));
  EXPECT_NEAR(std::stod(r[1][1]), 391.52, 0.01);
}

TEST(Cli, BadInputExitsTwoNamesTheFieldAndWritesNothing) {
  const fs::path dir = scratch_dir();
  const std::string out = (dir / "out.csv").string();
  struct Bad {
    std::string args, field;
  };
  const std::vector<Bad> bad = {
      {"response " + kCase + " --set foundation.ks=-1e7", "foundation.ks"},
      {"response " + kCase + " --set load.v=1400", "load.v"},  // shear-wave speed 1399.67 m/s
      {"response " + kCase + " --set beam.E2=1", "beam.E2"},
      {"response " + kCase + " --set foundation.xi=abc", "foundation.xi"},
      {"response " + kCase + " --x1 0:1", "--x1"},
      {"stiffness " + kCase + " --v 0:1500:100", "--v"},
      {"response cases/does_not_exist.toml", "CASE"},
  };
  for (const auto& b : bad) {
    const auto r = run(b.args + " --csv " + out);
    EXPECT_EQ(r.code, 2) << b.args << "\n" << r.err;
    EXPECT_NE(r.err.find(b.field), std::string::npos) << b.args << "\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << b.args << ": output left behind";
  }
  // A required key missing from a case file.
  std::ifstream in(std::string(TBEAM_SOURCE_DIR) + "/" + kCase);
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  t.erase(t.find("E = 2.0e11"), std::string("E = 2.0e11").size());
  const fs::path broken = fs::temp_directory_path() / "tbeam_cli_missing_E.toml";
  std::ofstream(broken) << t;
  const auto r = run("response " + broken.string() + " --csv " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("beam.E"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(Cli, SingularPointIsANumericalErrorWithContext) {
  // Undamped at rest at ω = √(k_s/m): K singular (eq 28). Exit 3, no file.
  const fs::path dir = scratch_dir();
  const auto r = run("response " + kCase +
                     " --set foundation.xi=0 --set load.v=0 --set load.omega_ratio=1 --csv " +
                     (dir / "o.csv").string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("critical"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(Cli, SummaryIsReadable) {
  const auto r = run("summary " + kCase);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* s :
       {"Dynamic stiffness", "critical velocity", "Response peaks", "supports the corrected"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, FemCsvJsonAndHistoryContracts) {
  const fs::path dir = scratch_dir();
  const std::string csvp = (dir / "fem.csv").string(), jsonp = (dir / "fem.json").string(),
                    hist = (dir / "hist.csv").string();
  const auto r =
      run("fem " + kCase + " --set fem.integrator=newmark --x1 -2:2:1 --csv " + csvp + " --json " +
          jsonp + " --history " + hist + " --history-x 70 --history-x1 0,1");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream c(csvp), j(jsonp), h(hist);
  std::stringstream cs, js, hs;
  cs << c.rdbuf();
  js << j.rdbuf();
  hs << h.rdbuf();
  const auto rows = csv(cs.str());
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(cs.str().substr(0, cs.str().find('\n')),
            "x1,Phi_re,Phi_im,Psi_re,Psi_im,M_re,M_im,V_re,V_im");
  for (const char* key : {"\"steps\"", "\"dofs\"", "\"wall_seconds\"", "\"layout\"",
                          "\"integrator\": \"newmark\"", "\"rho_inf\": 1,"})
    EXPECT_NE(js.str().find(key), std::string::npos) << key;
  EXPECT_EQ(hs.str().substr(0, hs.str().find('\n')), "t,w_x_70,w_x1_0,w_x1_1");
  EXPECT_GT(csv(hs.str()).size(), 100u);
  fs::remove_all(dir);
}

// The plan line before a run names the integrator, the beam, and why "auto"
// chose the integrator (not another automatic choice's note: it once quoted
// the domain's).
TEST(Cli, ThePlanLineNamesIntegratorBeamAndWhy) {
  const fs::path dir = scratch_dir();
  const std::string out = (dir / "fem.csv").string();
  const auto moving = run("fem " + kCase + " --x1 -2:2:1 --csv " + out);
  ASSERT_EQ(moving.code, 0) << moving.err;
  EXPECT_NE(moving.err.find("tbeam: FE plan: newmark, moving beam, "), std::string::npos)
      << moving.err;
  EXPECT_NE(moving.err.find(" — fem.integrator = \"newmark\" (auto): "), std::string::npos)
      << moving.err;
  const auto fixed = run("fem " + kCase + " --set fem.domain=fixed --x1 -2:2:1 --csv " + out);
  ASSERT_EQ(fixed.code, 0) << fixed.err;
  EXPECT_NE(fixed.err.find("tbeam: FE plan: newmark, fixed beam, "), std::string::npos)
      << fixed.err;
  fs::remove_all(dir);
}

TEST(Cli, FemBadInputNamesTheKeyAndWritesNothing) {
  const fs::path dir = scratch_dir();
  const std::string out = (dir / "fem.csv").string();
  for (const auto& [set, field] : {std::pair<std::string, std::string>{"fem.h=5", "fem.h"},
                                   {"fem.length=10", "fem.length"},
                                   {"fem.integrator=rk4", "fem.integrator"},
                                   {"fem.ida_linear_solver=lu", "fem.ida_linear_solver"},
                                   {"fem.rho_inf=1.5", "fem.rho_inf"},
                                   {"fem.periods=1.5", "fem.periods"},
                                   {"fem.rtol=2", "fem.rtol"}}) {
    const auto r = run("fem " + kCase + " --set " + set + " --csv " + out);
    EXPECT_EQ(r.code, 2) << set << "\n" << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << set << "\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << set;
  }
  fs::remove_all(dir);
}

TEST(Cli, VerifyExitCodesAndJsonContract) {
  const fs::path dir = scratch_dir();
  const std::string json = (dir / "v.json").string();
  const std::string fast = " --set fem.integrator=newmark --set fem.x1_min=-5 --set fem.x1_max=5";
  auto ok = run("verify " + kCase + fast + " --json " + json);
  EXPECT_EQ(ok.code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("RESULT: PASS"), std::string::npos) << ok.out;
  std::ifstream in(json);
  std::stringstream js;
  js << in.rdbuf();
  for (const char* key : {"\"pass\": true", "\"quantities\"", "\"Phi\"", "\"Psi\"", "\"M\"",
                          "\"V\"", "\"rel_l2\"", "\"rel_max\"", "\"tol\"", "\"fem\"", "\"steps\""})
    EXPECT_NE(js.str().find(key), std::string::npos) << key;
  // A deliberately broken FE variant must fail the gate: exit 1, not 2.
  auto broken = run("verify " + kCase + fast + " --set fem.defect=foundation_damping_sign");
  EXPECT_EQ(broken.code, 1) << broken.out << broken.err;
  EXPECT_NE(broken.out.find("FAIL"), std::string::npos);
  // Bad input: exit 2, key named.
  auto bad = run("verify " + kCase + fast + " --set compare.tol_Phi=-1");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("compare.tol_Phi"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

TEST(Cli, ExternalResultsWorkedExample) {
  // The documented example (docs/verification.md): our own FE model exports a history, verify
  // judges it.
  const fs::path dir = scratch_dir();
  const std::string hist = (dir / "history.csv").string();
  const std::string fast = " --set fem.integrator=newmark --set fem.x1_min=-5 --set fem.x1_max=5";
  ASSERT_EQ(run("fem " + kCase + fast + " --csv " + (dir / "fem.csv").string() +
                " --export-history " + hist)
                .code,
            0);
  const auto r = run("verify " + kCase + fast + " --fe-results " + hist);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("external results"), std::string::npos);
  EXPECT_NE(r.out.find("not given"), std::string::npos);  // M, V are not in a deflection history
  fs::remove_all(dir);
}

TEST(Cli, ConvergeEmitAndCollect) {
  const fs::path dir = scratch_dir();
  const std::string fast = " --set fem.integrator=newmark --set fem.x1_min=-5 --set fem.x1_max=5";
  const auto e =
      run("converge cases/uic60_constant_load.toml --h 0.16,0.08 --emit " + dir.string() + fast);
  ASSERT_EQ(e.code, 0) << e.err;
  ASSERT_TRUE(fs::exists(dir / "jobs.txt"));
  for (const char* stem : {"run_00", "run_01"}) {
    const auto v = run("verify " + (dir / (std::string(stem) + ".toml")).string() + " --json " +
                       (dir / (std::string(stem) + ".json")).string());
    EXPECT_EQ(v.code, 0) << v.out << v.err;
  }
  const auto c = run("collect " + dir.string());
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("Convergence study in h (2 runs)"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("0.16"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Cli, StudyNotesNameTheErrorThatDominates) {
  // Synthetic verify results (only the fields a study reads), so the
  // diagnostics are tested without the runs: V stalls at the finest pair
  // (order log2(1.10/1.05) = 0.07); Φ grows in the IDA variant.
  auto write = [](const fs::path& dir, const std::string& integrator, double rho_inf,
                  const std::vector<std::array<double, 3>>& rows) {  // h, Φ away, V away
    fs::create_directories(dir);
    int i = 0;
    for (const auto& [h, phi, v] : rows) {
      std::ofstream o(dir / ("run_0" + std::to_string(i++) + ".json"));
      o << "{\"h\": " << h << ", \"quantities\": {"
        << "\"Phi\": {\"away\": {\"rel_max\": " << phi << "}, \"full\": {\"rel_max\": " << phi
        << "}}, \"V\": {\"away\": {\"rel_max\": " << v << "}, \"full\": {\"rel_max\": " << v
        << "}}}, \"fem\": {\"integrator\": \"" << integrator << "\", \"rho_inf\": " << rho_inf
        << ", \"wall_seconds\": 1}}";
    }
  };
  const fs::path dir = scratch_dir();
  const std::vector<std::array<double, 3>> stall = {
      {0.08, 8e-5, 1.8e-3}, {0.04, 2e-5, 1.10e-3}, {0.02, 5e-6, 1.05e-3}};
  write(dir / "undamped", "newmark", 1.0, stall);
  write(dir / "damped", "newmark", 0.0, stall);
  write(dir / "ida", "ida", 1.0, {{0.08, 3e-4, 1e-3}, {0.04, 6e-4, 8e-4}, {0.02, 1e-3, 7e-4}});
  const auto u = run("collect " + (dir / "undamped").string());
  ASSERT_EQ(u.code, 0) << u.err;
  EXPECT_NE(u.out.find("V (away) stalls"), std::string::npos) << u.out;
  EXPECT_NE(u.out.find("fem.rho_inf=0"), std::string::npos) << u.out;
  const auto d = run("collect " + (dir / "damped").string());
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_EQ(d.out.find("stalls"), std::string::npos) << d.out;  // already damped: no advice
  const auto i = run("collect " + (dir / "ida").string());
  ASSERT_EQ(i.code, 0) << i.err;
  EXPECT_NE(i.out.find("Phi (away) grows"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("with IDA at fixed rtol"), std::string::npos) << i.out;
  EXPECT_EQ(u.out.find("with IDA at fixed rtol"), std::string::npos) << u.out;
  fs::remove_all(dir);
}

TEST(Cli, FiguresWriteEveryCsvOfFigs5To12) {
  const fs::path dir = scratch_dir();
  const auto r = run("figures " + kCase + " --out " + dir.string() + " --no-plots");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"fig5_critical_vs_ks.csv", "fig5_resonance_vs_ks.csv", "fig6_vcr_vs_omega.csv",
        "fig7_stiffness_corrected.csv", "fig7_stiffness_paper.csv", "fig8_stiffness_corrected.csv",
        "fig8_stiffness_paper.csv", "fig9_shape_functions.csv", "fig10_12_response_corrected.csv",
        "fig10_12_response_paper.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "fig8_stiffness_corrected.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "xi,v,K11_re,K11_im,K12_re,K12_im,K21_re,K21_im,K22_re,K22_im,det_re,det_im");
  // Fig 8 at ω = 400 rad/s: the undamped sweep must have no point skipped as
  // singular except possibly exactly at a critical speed (none on a 2 m/s grid).
  EXPECT_EQ(r.err.find("skipped"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// A train (docs/theory.md, "Load trains"): the closed form's commands take
// it, with the train amplification in the summary, and so does verify with
// tbeam's FE model, which passes a phased, unequal bogie and fails the same
// bogie run with its phases negated or its last load dropped, and verify of a
// history file of such runs (the CalculiX deck's own test is
// calculix_train.sh), and a convergence study; the paper's figures (of one
// load) refuse it naming load.offsets (exit 2), writing nothing.
TEST(Cli, TrainsAreTakenByTheClosedFormAndRefusedElsewhere) {
  const std::string train = " --set 'load.offsets=[1.25, -1.25]'";
  const auto r = run("response cases/uic60_paper.toml --x1 -2:2:0.5" + train);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = run("summary cases/uic60_paper.toml --x1 -10:10:0.05" + train);
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("Train of 2 loads"), std::string::npos);
  EXPECT_NE(s.out.find("amplification"), std::string::npos);
  EXPECT_NE(s.out.find("supports the corrected formulation"), std::string::npos);
  const fs::path dir = fs::temp_directory_path() / "tbeam_cli_train_refused";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto figures = run("figures cases/uic60_paper.toml --out " + dir.string() + train);
  EXPECT_EQ(figures.code, 2);
  EXPECT_NE(figures.err.find("load.offsets"), std::string::npos) << figures.err;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
  const auto study = run("converge cases/uic60_bogie.toml --h 0.3,0.15,0.075");
  EXPECT_EQ(study.code, 0) << study.out << study.err;
  const std::string bogie = train + " --set 'load.scales=[1, 0.8]' --set 'load.phases=[0, 0.8]'";
  const auto pass = run("verify cases/uic60_paper.toml" + bogie);
  EXPECT_EQ(pass.code, 0) << pass.out << pass.err;
  EXPECT_NE(pass.out.find("away = beyond each of the 2 loads"), std::string::npos) << pass.out;
  for (const char* defect : {"train_phase_sign", "train_load_dropped"}) {
    const auto fail = run("verify cases/uic60_paper.toml" + bogie + " --set fem.defect=" + defect);
    EXPECT_EQ(fail.code, 1) << defect << fail.out << fail.err;
  }
  // the bundled trains, each with its FE input alone altered
  for (const char* c : {"uic60_bogie.toml --set fem.defect=train_phase_sign",
                        "uic60_car_soft.toml --set fem.defect=train_load_dropped"}) {
    const auto fail = run(std::string("verify cases/") + c);
    EXPECT_EQ(fail.code, 1) << c << fail.out << fail.err;
  }
  // another code's results of a train: tbeam's own exported histories
  fs::create_directories(dir);
  for (const auto& [defect, code] : {std::pair{"none", 0}, std::pair{"train_load_dropped", 1}}) {
    const std::string h = (dir / (std::string(defect) + ".csv")).string();
    const auto fem =
        run("fem cases/uic60_bogie.toml --set fem.integrator=newmark --set fem.defect=" +
            std::string(defect) + " --export-history " + h + " --csv /dev/null");
    ASSERT_EQ(fem.code, 0) << fem.err;
    const auto judged = run("verify cases/uic60_bogie.toml --fe-results " + h);
    EXPECT_EQ(judged.code, code) << defect << judged.out << judged.err;
  }
  fs::remove_all(dir);
  const auto nothing = run("verify cases/uic60_paper.toml --set fem.defect=train_load_dropped");
  EXPECT_EQ(nothing.code, 2);
  EXPECT_NE(nothing.err.find("fem.defect"), std::string::npos) << nothing.err;
}
