// The CalculiX deck (interop/calculix_deck.hpp) read back as ccx would read it: the
// foundation's total stiffness and damping, the load's partition of unity and
// position at every increment, ccx's 20-character number fields, and what the
// deck refuses. (Running it through ccx is the `external` label's test.)
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "input_errors.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/physical_input.hpp"
#include "tbeam/interop/calculix_deck.hpp"
#include "uic60_rail.hpp"

namespace tbeam::interop {
using namespace tbeam::fem;
namespace {

struct Deck {
  std::string text;
  CalculixDeckInfo info;
  FemSetup setup;
  Model model;
  MovingLoad load;
};

Deck make_deck(double omega, FemOptions o = {},
               Model md = uic60_rail(Moduli::unrounded, 1.6e7, 0.3)) {
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200.0;
  L.omega = omega;
  o.h = 0.2;
  o.x1_min = -8;
  o.x1_max = 8;
  o = calculix_options(md, L, o);
  Deck d;
  d.setup = plan(md, L, o);
  std::ostringstream out;
  d.info = write_calculix_deck(out, md, L, d.setup, o, "test");
  d.text = out.str();
  d.model = md;
  d.load = L;
  return d;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// Σ constant × members over the element sets of one keyword (SPRING, DASHPOT).
double total_of(const std::vector<std::string>& lines, const std::string& type,
                const std::string& prefix) {
  std::map<std::string, int> members;
  double total = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string head = "*ELEMENT, TYPE=" + type + ", ELSET=" + prefix;
    if (lines[i].rfind(head, 0) == 0) {
      const std::string set = lines[i].substr(lines[i].find("ELSET=") + 6);
      std::size_t j = i + 1;
      while (j < lines.size() && lines[j][0] != '*') ++members[set], ++j;
    }
    const std::string key = (type == "SPRINGA" ? "*SPRING, ELSET=" : "*DASHPOT, ELSET=") + prefix;
    if (lines[i].rfind(key, 0) == 0) {
      const std::string set = lines[i].substr(lines[i].find("ELSET=") + 6);
      EXPECT_TRUE(lines[i + 1].empty()) << "SPRINGA/DASHPOTA take an empty line first";
      total += std::stod(lines[i + 2]) * members.at(set);
    }
  }
  return total;
}

TEST(CalculixDeck, FoundationSumsToTheBeamsStiffnessAndDamping) {
  for (const auto defect : {Defect::none, Defect::foundation_stiffness}) {
    FemOptions o;
    o.defect = defect;
    const Deck d = make_deck(0.0, o);
    const auto lines = lines_of(d.text);
    const double L = d.setup.layout.length;
    const double factor = defect == Defect::foundation_stiffness ? kDefectStiffnessFactor : 1.0;
    // lumped Winkler: tributary lengths sum to the beam's length (round-off)
    EXPECT_NEAR(total_of(lines, "SPRINGA", "ESPRING") / (factor * d.model.ks * L), 1.0, 1e-12);
    EXPECT_NEAR(total_of(lines, "DASHPOTA", "EDASH") / (d.model.cd * L), 1.0, 1e-12);
    // the layers: Σ a(x_i) m h against ∫ a m dx = 2 a_max m La / 4 (a = a_max s³),
    // the trapezoidal rule's O(h²) error on La / h = 40 intervals
    const auto& b = d.setup.layout;
    const double layers = 2.0 * b.absorb_strength * d.model.m * b.absorb_length / 4.0;
    EXPECT_NEAR(total_of(lines, "DASHPOTA", "EABSORB") / layers, 1.0, 2e-3);
  }
}

TEST(CalculixDeck, DamperSignDefectFlipsTheFoundationDamping) {
  FemOptions o;
  o.defect = Defect::foundation_damping_sign;
  const Deck d = make_deck(0.0, o);
  EXPECT_NEAR(
      total_of(lines_of(d.text), "DASHPOTA", "EDASH") / (d.model.cd * d.setup.layout.length), -1.0,
      1e-12);
}

/// The number on the line after `keyword` (its first field).
double first_field_after(const std::string& text, const std::string& keyword, int field = 0) {
  const auto lines = lines_of(text);
  for (std::size_t i = 0; i + 1 < lines.size(); ++i)
    if (lines[i].rfind(keyword, 0) == 0) {
      std::string row = lines[i + 1];
      for (int f = 0; f < field; ++f) row = row.substr(row.find(',') + 1);
      return std::stod(row);
    }
  return std::nan("");
}

TEST(CalculixDeck, AnInputErrorIsWrittenThroughTheFieldCalculixReads) {
  FemOptions o;
  const Deck base = make_deck(0.0, o);
  o.defect_input = static_cast<int>(physical_input_index("m").value());
  const Deck heavy = make_deck(0.0, o);  // density m/A, 3 % high
  EXPECT_NEAR(first_field_after(heavy.text, "*DENSITY") / first_field_after(base.text, "*DENSITY"),
              kDefaultDefectFactor, 1e-12);
  // k'AG through G: nu = E/(2G) - 1 with G 3 % high, E unchanged
  o.defect_input = static_cast<int>(physical_input_index("k'AG").value());
  const Deck shear = make_deck(0.0, o);
  const double E = first_field_after(shear.text, "*ELASTIC");
  const double nu = first_field_after(shear.text, "*ELASTIC", 1);
  EXPECT_NEAR(E / (2.0 * (1.0 + nu)) / shear.model.G, kDefaultDefectFactor, 1e-12);
  EXPECT_EQ(E, first_field_after(base.text, "*ELASTIC"));
  // J alone cannot be wrong in a B31 deck: refused, naming the key
  o.defect_input = static_cast<int>(physical_input_index("J").value());
  try {
    make_deck(0.0, o);
    ADD_FAILURE() << "a J error in a B31 deck was written";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), keys::kFemDefectInput);
  }
}

/// Amplitude tables per node id: (time, value) rows.
std::map<int, std::vector<std::pair<double, double>>> amplitudes(const std::string& text) {
  std::map<int, std::vector<std::pair<double, double>>> out;
  const auto lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("*AMPLITUDE, NAME=A", 0) != 0) continue;
    const int node = std::stoi(lines[i].substr(18));
    for (std::size_t j = i + 1; j < lines.size() && lines[j][0] != '*'; ++j) {
      const auto comma = lines[j].find(',');
      out[node].emplace_back(std::stod(lines[j].substr(0, comma)),
                             std::stod(lines[j].substr(comma + 1)));
    }
  }
  return out;
}

double value_at(const std::vector<std::pair<double, double>>& table, double t) {
  if (t <= table.front().first) return table.front().second;  // ccx holds the ends
  if (t >= table.back().first) return table.back().second;
  for (std::size_t i = 1; i < table.size(); ++i)
    if (t <= table[i].first) {
      const auto& [t0, a0] = table[i - 1];
      const auto& [t1, a1] = table[i];
      return a0 + (a1 - a0) * (t - t0) / (t1 - t0);
    }
  return 0.0;
}

TEST(CalculixDeck, LoadIsThePointForceAtEveryIncrement) {
  const Deck d = make_deck(390.0);
  const auto amp = amplitudes(d.text);
  const auto& b = d.setup.layout;
  ASSERT_GT(amp.size(), 10u);
  for (long k = 0; k <= d.info.increments; k += 7) {
    const double t = static_cast<double>(k) * d.setup.dt;
    double sum = 0, moment = 0;
    for (const auto& [node, table] : amp) {
      const double a = value_at(table, t);
      sum += a;
      moment += a * (node - 1) * b.h;
    }
    const double expected = std::cos(d.load.omega * t) * ramp_factor(b, t);
    // hat functions: a partition of unity that reproduces x (round-off)
    EXPECT_NEAR(sum, expected, 1e-12) << "t = " << t;
    if (std::abs(expected) > 1e-3) {
      EXPECT_NEAR(moment / sum, b.x_start + d.load.v * t, 1e-9) << "t = " << t;
    }
  }
}

/// The fields of a data line that ccx reads as reals, by keyword: there a
/// number without a decimal point would be read as an integer (a spring
/// constant "1600000" is taken for a degree of freedom).
std::vector<std::size_t> real_fields(const std::string& keyword, int data_line) {
  if (keyword == "*NODE") return {1, 2, 3};
  if (keyword == "*AMPLITUDE" || keyword == "*DYNAMIC" || keyword == "*ELASTIC") return {0, 1};
  if (keyword == "*DENSITY") return {0};
  if (keyword == "*SPRING" || keyword == "*DASHPOT")
    return data_line == 1 ? std::vector<std::size_t>{0} : std::vector<std::size_t>{};
  if (keyword == "*BEAM SECTION")
    return data_line == 0 ? std::vector<std::size_t>{0, 1} : std::vector<std::size_t>{0, 1, 2};
  if (keyword == "*CLOAD") return {2};
  return {};
}

TEST(CalculixDeck, EveryNumberFitsCcxsTwentyCharacterFields) {
  for (const double omega : {0.0, 390.0}) {
    const Deck d = make_deck(omega);
    std::string keyword;
    int data_line = 0;
    std::size_t reals = 0;
    for (const auto& line : lines_of(d.text)) {
      if (line.rfind("**", 0) == 0) continue;
      if (!line.empty() && line[0] == '*') {
        keyword = line.substr(0, line.find(','));
        data_line = 0;
        continue;
      }
      std::vector<std::string> fields;
      std::istringstream in(line);
      for (std::string f; std::getline(in, f, ',');)
        fields.push_back(
            f.substr(f.find_first_not_of(' ') == std::string::npos ? 0 : f.find_first_not_of(' ')));
      for (const auto& f : fields) {
        if (keyword == "*HEADING") continue;  // a title, not a number
        EXPECT_LE(f.size(), 20u) << keyword << ": " << line;
      }
      for (const std::size_t k : real_fields(keyword, data_line)) {
        ASSERT_LT(k, fields.size()) << keyword << ": " << line;
        EXPECT_NE(fields[k].find('.'), std::string::npos) << keyword << ": " << line;
        ++reals;
      }
      ++data_line;
    }
    EXPECT_GT(reals, 1000u);  // the check saw the deck's reals
  }
}

TEST(CalculixDeck, OneDynamicStepOverTheWholeRunWithOutputAtTheSamples) {
  const Deck d = make_deck(390.0);
  std::size_t steps = 0;
  for (const auto& line : lines_of(d.text)) steps += line.rfind("*STEP", 0) == 0;
  EXPECT_EQ(steps, 1u);
  EXPECT_NE(d.text.find("*DYNAMIC, DIRECT, ALPHA=0."), std::string::npos);
  EXPECT_GE(d.info.t_end, d.setup.t_end);
  EXPECT_LT(d.info.t_end, d.setup.t_end + d.setup.sample_dt + d.setup.dt);
  EXPECT_EQ(d.info.increments % d.info.output_stride, 0);
  EXPECT_NE(d.text.find("*EL FILE, SECTION FORCES"), std::string::npos);
}

TEST(CalculixDeck, RefusesWhatItCannotModelNamingTheKey) {
  auto refused = [](Model md, MovingLoad L, FemOptions o, const std::string& key) {
    o.h = 0.2;
    std::ostringstream out;
    try {
      write_calculix_deck(out, md, L, plan(md, L, o), o, "t");
      ADD_FAILURE() << "accepted; expected an error naming " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  const Model md = uic60_rail(Moduli::unrounded, 1.6e7, 0.3);
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200;
  Model axial = md;
  axial.N = 1e5;
  refused(axial, L, {}, "beam.N");
  MovingLoad couple = L;
  couple.M0 = 10;
  refused(md, couple, {}, "load.M0");
  FemOptions damped;
  damped.rho_inf = 0.3;
  refused(md, L, damped, "fem.rho_inf");
  refused(md, L, {}, "fem.start");  // planned without calculix_options: the moving-frame start
}

// ccx runs the deck from rest under the ramp to its planned end: the export's
// options say so, and refuse the start and stop it cannot honour.
TEST(CalculixDeck, StartsFromRestUnderTheRampAndRunsThePlannedTravel) {
  const Deck d = make_deck(0.0);
  EXPECT_EQ(d.setup.start, Start::rest);
  EXPECT_EQ(d.setup.stop, StopRule::planned);
  EXPECT_GT(d.setup.layout.ramp, 0.0);
  EXPECT_TRUE(d.setup.checks.starts.empty());
  const Model md = uic60_rail(Moduli::unrounded, 1.6e7, 0.3);
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200;
  FemOptions o;
  o.start = Start::moving_frame;
  test::expect_input_error([&] { calculix_options(md, L, o); }, "fem.start");
  o = {};
  o.stop = StopRule::evidence;
  test::expect_input_error([&] { calculix_options(md, L, o); }, "fem.stop");
}

}  // namespace
}  // namespace tbeam::interop
