// The paper's figures' data (verify/figures.hpp) without the executable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tbeam/verify/figures.hpp"

using namespace tbeam;
using namespace tbeam::verify;
namespace fs = std::filesystem;

namespace {

ResolvedCase paper_case(const std::vector<std::string>& sets = {}) {
  return resolve(std::string(TBEAM_SOURCE_DIR) + "/cases/uic60_paper.toml", sets);
}

}  // namespace

TEST(Figures, EveryCsvIsAFileTheCommandsCheck) {
  const auto figs = paper_figures(paper_case());
  const auto files = paper_figure_files();
  ASSERT_EQ(figs.size(), 10u);
  for (std::size_t i = 0; i < figs.size(); ++i) EXPECT_EQ(figs[i].file, files[i]);
  for (int fig = 5; fig <= 12; ++fig)
    EXPECT_NE(std::find(files.begin(), files.end(), "fig" + std::to_string(fig) + ".png"),
              files.end());
}

TEST(Figures, TheShapeFunctionsAreTheUnitDisplacementsAtTheLoad) {
  // Eq (27): Φ = φ1 Δ1 + φ2 Δ2, Ψ = ψ1 Δ1 + ψ2 Δ2, so at x1 = 0 φ1 = ψ2 = 1, φ2 = ψ1 = 0.
  const auto figs = paper_figures(paper_case());
  const auto fig9 = std::find_if(
      figs.begin(), figs.end(), [](const auto& f) { return f.file == "fig9_shape_functions.csv"; });
  ASSERT_NE(fig9, figs.end());
  const CsvTable t = fig9->table({});
  std::size_t at_load = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.at(r, 1) != 0.0) continue;
    ++at_load;
    EXPECT_NEAR(t.at(r, 2), 1.0, 1e-12);                          // phi1_re
    EXPECT_NEAR(std::hypot(t.at(r, 4), t.at(r, 5)), 0.0, 1e-12);  // phi2
    EXPECT_NEAR(std::hypot(t.at(r, 6), t.at(r, 7)), 0.0, 1e-12);  // psi1
    EXPECT_NEAR(t.at(r, 8), 1.0, 1e-12);                          // psi2_re
  }
  EXPECT_EQ(at_load, 6u);  // one x1 = 0 per ω/ω_r
}

TEST(Figures, WritingLeavesEveryCsvAndNoPngWithoutPlots) {
  const fs::path dir = fs::temp_directory_path() / "tbeam_test_figures";
  fs::remove_all(dir);
  int skipped = 0;
  const auto w = write_paper_figures(paper_case(), dir.string(), false,
                                     [&](const SkippedPoint&) { ++skipped; });
  EXPECT_EQ(w.files.size(), 10u);
  EXPECT_TRUE(w.not_rendered.empty());
  for (const auto& f : w.files) EXPECT_TRUE(fs::is_regular_file(f)) << f;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".png");
  fs::remove_all(dir);
}
