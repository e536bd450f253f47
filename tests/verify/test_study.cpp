// verify/ as a library: study notes from rows, and a study row taken from a
// run equal to the one read back from that run's JSON (the collect path).
#include <gtest/gtest.h>

#include "tbeam/verify/study.hpp"
#include "tbeam/verify/verification.hpp"

using namespace tbeam;
using namespace tbeam::verify;

namespace {

StudyRow row(double h, double phi, double v, const std::string& integrator, double rho_inf) {
  StudyRow r{};
  r.param = h;
  r.present = {true, false, false, true};
  r.away = {phi, 0, 0, v};
  r.full = {phi, 0, 0, v};
  r.integrator = integrator;
  r.rho_inf = rho_inf;
  return r;
}

bool has_note(const Study& s, const std::string& text) {
  for (const auto& n : s.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(VerifyStudy, NotesNameTheErrorThatDominates) {
  // V stalls at the finest pair (order log2(1.10/1.05) = 0.07) with undamped
  // Newmark; with rho_inf = 0 there is nothing to advise; Φ grows under IDA.
  auto stall = [](const std::string& integrator, double rho_inf) {
    return std::vector<StudyRow>{row(0.02, 5e-6, 1.05e-3, integrator, rho_inf),
                                 row(0.08, 8e-5, 1.8e-3, integrator, rho_inf),
                                 row(0.04, 2e-5, 1.10e-3, integrator, rho_inf)};
  };
  const Study u = analyse_study(stall("newmark", 1.0), StudyParameter::h);
  EXPECT_DOUBLE_EQ(u.p.front(), 0.08);  // sorted coarsest first
  EXPECT_NEAR(u.orders[0][0], 2.0, 1e-12);
  EXPECT_TRUE(has_note(u, "V (away) stalls"));
  EXPECT_TRUE(has_note(u, "fem.rho_inf=0"));
  EXPECT_TRUE(analyse_study(stall("newmark", 0.0), StudyParameter::h).notes.empty());
  const Study i = analyse_study({row(0.08, 3e-4, 1e-3, "ida", 1), row(0.04, 6e-4, 8e-4, "ida", 1),
                                 row(0.02, 1e-3, 7e-4, "ida", 1)},
                                StudyParameter::h);
  EXPECT_TRUE(has_note(i, "Phi (away) grows"));
  EXPECT_TRUE(has_note(i, "with IDA at fixed rtol"));
}

TEST(VerifyStudy, ARowFromARunEqualsTheRowReadBackFromItsJson) {
  const ResolvedCase rc =
      resolve(std::string(TBEAM_SOURCE_DIR) + "/cases/uic60_constant_load.toml", {"fem.h=0.16"});
  const VerifyRun r = run_verify(rc);
  for (const auto param : {StudyParameter::h, StudyParameter::dt}) {
    const StudyRow a = study_row(r, param), b = row_from_json(verify_json(rc, r), param, "test");
    EXPECT_EQ(a.param, b.param) << to_string(param);
    EXPECT_EQ(a.away, b.away);
    EXPECT_EQ(a.full, b.full);
    EXPECT_EQ(a.present, b.present);
    EXPECT_EQ(a.functional_fe, b.functional_fe);
    EXPECT_EQ(a.functional_exact, b.functional_exact);
    EXPECT_EQ(a.integrator, b.integrator);
    EXPECT_EQ(a.rho_inf, b.rho_inf);
  }
}

TEST(VerifyStudy, AQuantityARunCannotJudgeIsTheOnlyOneTheStudyCannotJudge) {
  // Φ at order 2 in every run; V's ripple makes it unjudgeable in the middle
  // run (its own reason, as ccx's section forces give): Φ is still judged.
  std::vector<StudyRow> rows = {row(0.4, 1.6e-2, 1e-2, "", 1), row(0.2, 4e-3, 5e-3, "", 1),
                                row(0.1, 1e-3, 2.5e-3, "", 1)};
  rows[1].verdict = "cannot_judge";
  rows[1].quantity_reason[3] = "V: not steady";
  const auto phi = compare::parse_formal_orders("Phi=2", "--formal-order");
  EXPECT_EQ(analyse_study(rows, StudyParameter::h, phi).order->verdict, compare::Verdict::pass);
  const auto both = compare::parse_formal_orders("Phi=2,V=1", "--formal-order");
  const Study s = analyse_study(rows, StudyParameter::h, both);
  EXPECT_EQ(s.order->q[0].verdict, compare::Verdict::pass);
  EXPECT_EQ(s.order->q[3].verdict, compare::Verdict::cannot_judge);
  EXPECT_NE(s.order->reason.find("run 2"), std::string::npos) << s.order->reason;
  EXPECT_EQ(study_verdict(s), compare::Verdict::cannot_judge);
  // Reported without formal orders, the study is not "ok" over an unjudged quantity.
  EXPECT_EQ(study_verdict(analyse_study(rows, StudyParameter::h)), compare::Verdict::cannot_judge);
  rows[1].verdict = "fail";  // a failed run's unjudged quantity: still not judged
  EXPECT_EQ(study_verdict(analyse_study(rows, StudyParameter::h)), compare::Verdict::cannot_judge);
  rows[1].verdict = "cannot_judge";
  // A run with a whole-run reason: the study cannot judge, naming it.
  rows[1].quantity_reason[3].clear();
  rows[1].reason = "nothing to judge";
  const Study w = analyse_study(rows, StudyParameter::h, phi);
  EXPECT_EQ(w.order->verdict, compare::Verdict::cannot_judge);
  EXPECT_NE(w.order->reason.find("run 2 (h = 0.2) cannot be judged"), std::string::npos)
      << w.order->reason;
}
