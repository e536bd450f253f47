// verify::export_calculix (verify/export_calculix.hpp): the notes on where
// ccx's B31 is not the case's beam say what a --set of the beam needs on a
// case whose frequency is given as load.omega_ratio (ω moves with k' and J),
// and the files' paths are made from the directory as meant ("run/" is "run").
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tbeam/verify/export_calculix.hpp"

namespace {

using namespace tbeam;

const std::string kCase = std::string(TBEAM_SOURCE_DIR) + "/tests/cli/data/ccx_fast.toml";

std::vector<std::string> notes(const std::vector<std::string>& sets) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "tbeam_export_notes";
  return verify::export_calculix(verify::resolve(kCase, sets), dir.string(), "beam", false).notes;
}

}  // namespace

TEST(ExportCalculix, ABeamSetOnAnOmegaRatioCaseMustBeExportedToo) {
  // ω = ratio × ω_r(J): judging with --set beam.J alone judges another ω
  const auto ratio = notes({"load.omega_ratio=1", "beam.J=0.25"});
  ASSERT_EQ(ratio.size(), 1u);
  const std::string& j = ratio[0];
  EXPECT_NE(j.find("--set beam.J=0.24022950819672131 (to export and verify)"), std::string::npos)
      << j;
  EXPECT_NE(j.find("this case gives load.omega_ratio, so omega = 1 x omega_r moves with beam.J: "
                   "export the deck again with the same --set, or give export and verify both "
                   "--set load.omega="),
            std::string::npos)
      << j;
  const auto kappa = notes({"load.omega_ratio=1", "beam.kappa=0.8333"});
  ASSERT_EQ(kappa.size(), 1u);
  EXPECT_NE(kappa[0].find("moves with beam.kappa: export the deck again with the same --set"),
            std::string::npos)
      << kappa[0];
  // ω given as load.omega does not move: no such clause
  const auto fixed = notes({"beam.J=0.25"});
  ASSERT_EQ(fixed.size(), 1u);
  EXPECT_EQ(fixed[0].find("omega_ratio"), std::string::npos) << fixed[0];
  EXPECT_TRUE(notes({}).empty());  // the test case is B31's own beam
}

TEST(ExportCalculix, TheDirectoryIsTakenAsMeant) {
  for (const std::string dir : {"run", "run/", "run//", ".//run///"}) {
    const auto files = verify::calculix_export_files(dir, "beam");
    const std::string stem = dir[0] == '.' ? "./run/beam" : "run/beam";
    EXPECT_EQ(files, (std::vector<std::string>{stem + ".inp", stem + ".tbeam.json", stem + ".frd"}))
        << dir;
  }
  EXPECT_EQ(verify::calculix_export_files("/", "beam")[0], "/beam.inp");
  EXPECT_EQ(verify::normal_dir("/"), "/");
  EXPECT_EQ(verify::normal_dir("//"), "/");
}
