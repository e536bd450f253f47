// Case-file schema: parse, override, type-check, range-check.
#include "tbeam/casefile/case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <toml.hpp>

#include "case_text.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/text.hpp"

namespace tbeam {
namespace {

constexpr auto kNumber = OptionKind::number;
constexpr auto kText = OptionKind::text;
constexpr auto kChoice = OptionKind::choice;
constexpr auto kList = OptionKind::number_list;

/// load.phase_rule's values.
constexpr const char* kPhaseRuleGiven = "given";
constexpr const char* kPhaseRuleIrregularity = "irregularity";

/// The keys this module reads itself (the model, the load, the case's
/// names): key, kind, unit, help, allowed, default (empty: required), choices,
/// exclusive_with. Names and fixed ranges come from core/model_keys.hpp; the
/// ranges are checked by core's validate() and below, `allowed` states them
/// for errors and the reference.
OptionInfo info(const char* key, OptionKind kind, const char* unit, const char* help,
                const std::string& allowed, const char* default_text,
                std::vector<std::string> choices = {}, const char* exclusive_with = "") {
  OptionInfo k = option_info(key, kind, unit, help, allowed, default_text);
  k.choices = std::move(choices);
  k.exclusive_with = exclusive_with;
  return k;
}

/// A declared range as the reference and errors print it.
std::string range(const char* key) {
  return keys::range_of(key).text();
}

/// analytic.formulation: its values and default from the one name table
/// (core/formulation.hpp).
OptionInfo formulation_key() {
  const auto names = choice_names(kFormulations);
  OptionInfo k =
      option_info(keys::kAnalyticFormulation, kChoice, "",
                  "the closed form: K+ and K- corrected, or eqs 21-22 as printed (theory.md)",
                  quoted_list(names), fmt::format("\"{}\"", to_string(Case{}.formulation)));
  k.choices = names;
  return k;
}

const std::vector<OptionInfo>& own_keys() {
  static const std::vector<OptionInfo> declared = {
      info(keys::kCaseName, kText, "", "free text, one line of printable characters", "", "\"\""),
      info(keys::kCaseDescription, kText, "", "free text, one line of printable characters", "",
           "\"\""),
      info(keys::kCaseTags, kText, "",
           "free text; \"long\" keeps the case out of the default CTest run", "", "\"\""),
      info(keys::kBeamE, kNumber, "Pa", "Young's modulus", range(keys::kBeamE), ""),
      info(keys::kBeamG, kNumber, "Pa", "shear modulus", range(keys::kBeamG), "", {},
           keys::kBeamNu),
      info(keys::kBeamNu, kNumber, "", "Poisson ratio, G = E/(2(1+nu))", range(keys::kBeamNu), "",
           {}, keys::kBeamG),
      info(keys::kBeamA, kNumber, "m^2", "cross-section area", range(keys::kBeamA), ""),
      info(keys::kBeamI, kNumber, "m^4", "second moment of area", range(keys::kBeamI), ""),
      info(keys::kBeamKappa, kNumber, "", "shear coefficient k'", range(keys::kBeamKappa), ""),
      info(keys::kBeamM, kNumber, "kg/m", "mass per length", range(keys::kBeamM), ""),
      info(keys::kBeamJ, kNumber, "kg m", "rotary inertia per length", range(keys::kBeamJ),
           "m I/A"),
      info(keys::kBeamN, kNumber, "N", "axial force, compression > 0",
           "below N_cr = 2 sqrt(k_s EI) - k_s EI/(k'AG), buckling on the foundation (theory.md)",
           "0"),
      info(keys::kFoundationKs, kNumber, "N/m^2", "foundation stiffness",
           range(keys::kFoundationKs), ""),
      info(keys::kFoundationXi, kNumber, "", "damping ratio c_d/(2 sqrt(m k_s))",
           range(keys::kFoundationXi), "", {}, keys::kFoundationCd),
      info(keys::kFoundationCd, kNumber, "N s/m^2", "viscous damping", range(keys::kFoundationCd),
           "", {}, keys::kFoundationXi),
      info(keys::kLoadF0, kNumber, "N", "force amplitude, +y",
           "0 or a magnitude in [1e-200, 1e200]; an FE run needs a static deflection scale in "
           "[1e-150, 1e150] m",
           ""),
      info(keys::kLoadM0, kNumber, "N m", "couple amplitude, in the sense of +Psi",
           "0 or a magnitude in [1e-200, 1e200]", "0"),
      info(keys::kLoadV, kNumber, "m/s", "speed",
           "[0, v_s sqrt(1 - 1e-6)), v_s the lower of the shear-wave and bar speeds (theory.md)",
           ""),
      info(keys::kLoadOmega, kNumber, "rad/s", "circular frequency", range(keys::kLoadOmega), "",
           {}, keys::kLoadOmegaRatio),
      info(keys::kLoadOmegaRatio, kNumber, "",
           "omega / omega_r(v), omega_r the lowest undamped resonance at v",
           range(keys::kLoadOmegaRatio), "", {}, keys::kLoadOmega),
      info(keys::kLoadOffsets, kList, "m",
           "moving-frame positions of a train's loads, + ahead of x1 = 0 (theory.md, load trains)",
           fmt::format("1 to {} values, each in [-{:g}, {:g}], no two within {:g} m",
                       kMaxTrainLoads, kMaxTrainOffset, kMaxTrainOffset, kMinLoadSeparation),
           "[0]: one load"),
      info(keys::kLoadScales, kList, "", "amplitude factor of each load on F0 and M0",
           "one finite value per load", "all 1"),
      info(keys::kLoadPhases, kList, "rad",
           "phase of each load: load i is s_i F0 e^{i(omega t + phi_i)}",
           "one finite value per load", "all 0"),
      info(keys::kLoadPhaseRule, kChoice, "",
           "\"given\": load.phases; \"irregularity\": phi_i = omega o_i / v, wheels over one "
           "periodic rail irregularity (a trailing wheel lags)",
           "\"given\", \"irregularity\"", "\"given\"", {kPhaseRuleGiven, kPhaseRuleIrregularity}),
      formulation_key(),
  };
  return declared;
}

/// The keys of a case: this module's, then the modules' (`module_keys`).
class Schema {
 public:
  explicit Schema(const std::vector<OptionInfo>& module_keys) : keys_(own_keys()) {
    for (const auto& k : module_keys) {
      if (find(k.key)) throw std::logic_error("case key declared twice: " + k.key);
      keys_.push_back(k);
    }
  }
  const OptionInfo* find(const std::string& key) const {
    for (const auto& k : keys_)
      if (k.key == key) return &k;
    return nullptr;
  }
  std::string known_keys() const {
    std::string out;
    for (const auto& k : keys_) out += (out.empty() ? "" : ", ") + k.key;
    return out;
  }
  const std::vector<OptionInfo>& keys() const { return keys_; }
  std::size_t own_count() const { return own_keys().size(); }

 private:
  std::vector<OptionInfo> keys_;
};

struct Entry {
  toml::value value;
  std::string origin;  ///< "file" or "--set"
};
using Flat = std::map<std::string, Entry>;

void flatten(const toml::value& root, const std::string& origin, const Schema& schema, Flat& flat) {
  if (!root.is_table()) throw InputError(origin, "a case file must be a TOML table");
  for (const auto& [section, table] : root.as_table()) {
    if (!table.is_table())
      throw InputError(section.empty() ? std::string("\"\"") : section,
                       fmt::format("top-level key '{}' is not a section; known keys: {}", section,
                                   schema.known_keys()));
    for (const auto& [key, value] : table.as_table()) {
      const std::string full = section + "." + key;
      if (!schema.find(full))
        throw InputError(
            full, fmt::format("unknown key in {}; known keys: {}", origin, schema.known_keys()));
      flat[full] = Entry{value, "file"};
    }
  }
}

/// One override of `layer` (its name in messages: "--set", "the sweep
/// point"): it replaces the key and an earlier layer's (or the file's)
/// alternative; both keys of an exclusive pair in one layer are refused.
void apply_override(const std::string& assignment, const OverrideLayer& layer, const Schema& schema,
                    Flat& flat) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", fmt::format("'{}' is not of the form section.key=value", assignment));
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const OptionInfo* spec = schema.find(key);
  if (!spec)
    throw InputError(
        key, fmt::format("unknown key in {}; known keys: {}", layer.origin, schema.known_keys()));
  if (!spec->exclusive_with.empty()) {
    const auto other = flat.find(spec->exclusive_with);
    if (other != flat.end() && other->second.origin == layer.origin)
      throw InputError(key, fmt::format("{} gives both '{}' and '{}': give exactly one of the two",
                                        layer.origin, spec->exclusive_with, key));
    flat.erase(spec->exclusive_with);
  }
  flat[key] = Entry{parse_value_text(key, text), layer.origin};
}

std::string a_or_an(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

class Reader {
 public:
  Reader(const Flat& flat, const Schema& schema) : flat_(flat), schema_(schema) {}

  std::optional<double> number(const std::string& key) {
    auto it = flat_.find(key);
    if (it == flat_.end()) return std::nullopt;
    const auto& v = it->second.value;
    double x;
    // toml11 clamps an integer beyond int64 to its limits and a float beyond
    // double to ±DBL_MAX without a word: those exact values are taken as the
    // overflow they almost surely are.
    if (v.is_floating())
      x = v.as_floating();
    else if (v.is_integer())
      x = static_cast<double>(v.as_integer());
    else
      throw InputError(key, fmt::format("must be a number (from {}); got {}", it->second.origin,
                                        a_or_an(toml::stringize(v.type()))));
    if (!std::isfinite(x)) throw InputError(key, fmt::format("must be finite; got {}", x));
    const bool clamped =
        (v.is_integer() && (v.as_integer() == std::numeric_limits<std::int64_t>::max() ||
                            v.as_integer() == std::numeric_limits<std::int64_t>::min())) ||
        (v.is_floating() && std::abs(x) == std::numeric_limits<double>::max());
    if (clamped)
      throw InputError(key, fmt::format("the value (from {}) is beyond the range of a 64-bit {} "
                                        "and was not read; give the value within that range (as "
                                        "a float, e.g. 1e20, for large numbers); the key's own "
                                        "allowed range is then checked",
                                        it->second.origin, v.is_integer() ? "integer" : "double"));
    used(key, format_exact(x));
    return x;
  }
  std::optional<std::string> text(const std::string& key) {
    auto it = flat_.find(key);
    if (it == flat_.end()) return std::nullopt;
    const auto& v = it->second.value;
    if (!v.is_string())
      throw InputError(key, fmt::format("must be a string (from {}); got {}", it->second.origin,
                                        a_or_an(toml::stringize(v.type()))));
    std::string s = v.as_string().str;
    // Free text is printed in tables and reports: a line break or a terminal
    // control sequence there could forge a "RESULT: PASS" line.
    for (const unsigned char c : s)
      if ((c < 0x20 && c != '\t') || c == 0x7F)
        throw InputError(key, fmt::format("must be one line of printable text (from {}); it holds "
                                          "the control character U+{:04X}",
                                          it->second.origin, static_cast<unsigned>(c)));
    used(key, toml_quote(s));
    return s;
  }
  /// A list of numbers (a TOML array), each finite; nullopt when not given.
  std::optional<std::vector<double>> numbers(const std::string& key) {
    auto it = flat_.find(key);
    if (it == flat_.end()) return std::nullopt;
    const auto& v = it->second.value;
    if (!v.is_array())
      throw InputError(key, fmt::format("must be a list of numbers, e.g. [0, -2.5] (from {}); got "
                                        "{}",
                                        it->second.origin, a_or_an(toml::stringize(v.type()))));
    std::vector<double> out;
    std::string echo;
    for (const auto& e : v.as_array()) {
      if (!e.is_floating() && !e.is_integer())
        throw InputError(key, fmt::format("element {} is {}: every element must be a number "
                                          "(from {})",
                                          out.size() + 1, a_or_an(toml::stringize(e.type())),
                                          it->second.origin));
      const double x = e.is_floating() ? e.as_floating() : static_cast<double>(e.as_integer());
      if (!std::isfinite(x))
        throw InputError(key, fmt::format("element {} is {}: must be finite", out.size() + 1, x));
      out.push_back(x);
      echo += (echo.empty() ? "" : ", ") + format_exact(x);
    }
    used(key, "[" + echo + "]");
    return out;
  }
  double required(const std::string& key) {
    auto x = number(key);
    if (!x) throw InputError(key, fmt::format("required key is missing ({})", help(key)));
    return *x;
  }
  /// Exactly one of a/b; returns which (0 or 1) and its value.
  std::pair<int, double> one_of(const std::string& a, const std::string& b) {
    const bool has_a = flat_.count(a) != 0, has_b = flat_.count(b) != 0;
    if (has_a && has_b)
      throw InputError(a, fmt::format("give exactly one of '{}' and '{}', not both", a, b));
    if (!has_a && !has_b)
      throw InputError(a, fmt::format("required: give exactly one of '{}' ({}) or '{}' ({})", a,
                                      help(a), b, help(b)));
    return has_a ? std::make_pair(0, *number(a)) : std::make_pair(1, *number(b));
  }
  std::vector<std::string> resolved;

 private:
  std::string help(const std::string& key) const {
    const OptionInfo* k = schema_.find(key);
    return k->unit.empty() ? k->help : k->help + " [" + k->unit + "]";
  }
  void used(const std::string& key, const std::string& value) {
    resolved.push_back(fmt::format("{} = {}", key, value));
  }
  const Flat& flat_;
  const Schema& schema_;
};

/// `x` within `key`'s declared range (core/model_keys.hpp).
void require_range(const char* key, double x) {
  const Interval& r = keys::range_of(key);
  if (!r.contains(x))
    throw InputError(
        key, fmt::format("{} is out of range; allowed range {}", format_exact(x), r.text()));
}

/// load.offsets, load.scales, load.phases and load.phase_rule (core/train.hpp).
void read_train(Reader& r, Case& c) {
  const auto offsets = r.numbers(keys::kLoadOffsets);
  const auto scales = r.numbers(keys::kLoadScales);
  const auto phases = r.numbers(keys::kLoadPhases);
  const std::string rule = r.text(keys::kLoadPhaseRule).value_or(kPhaseRuleGiven);
  if (rule != kPhaseRuleGiven && rule != kPhaseRuleIrregularity)
    throw InputError(keys::kLoadPhaseRule, fmt::format("\"{}\" is not one of \"{}\", \"{}\"", rule,
                                                       kPhaseRuleGiven, kPhaseRuleIrregularity));
  c.irregularity_phases = rule == kPhaseRuleIrregularity;
  if (c.irregularity_phases && phases)
    throw InputError(keys::kLoadPhases,
                     "is given with load.phase_rule = \"irregularity\", which sets the phases: "
                     "give one of the two");
  if (c.irregularity_phases && !(c.load.v > 0))
    throw InputError(keys::kLoadPhaseRule,
                     "\"irregularity\" sets phi_i = omega o_i / v: it needs load.v > 0");
  if (!offsets && (scales || phases))
    throw InputError(scales ? keys::kLoadScales : keys::kLoadPhases,
                     "is given without load.offsets: give the loads' offsets (e.g. [0, -2.5])");
  if (!offsets && c.irregularity_phases)
    throw InputError(keys::kLoadPhaseRule,
                     "\"irregularity\" is given without load.offsets: it sets a train's phases; "
                     "give the loads' offsets (e.g. [0, -2.5])");
  if (offsets)
    c.train = make_train(*offsets, scales.value_or(std::vector<double>{}),
                         phases.value_or(std::vector<double>{}));
}

Case build(const Flat& flat, const Schema& schema, const std::string& origin) {
  Reader r(flat, schema);
  Case c;
  c.source = origin;
  c.name = r.text(keys::kCaseName).value_or("");
  c.description = r.text(keys::kCaseDescription).value_or("");
  c.tags = r.text(keys::kCaseTags).value_or("");

  Model& m = c.model;
  m.E = r.required(keys::kBeamE);
  require_range(keys::kBeamE, m.E);
  auto [g_kind, g_value] = r.one_of(keys::kBeamG, keys::kBeamNu);
  if (g_kind == 0) {
    m.G = g_value;
  } else {
    require_range(keys::kBeamNu, g_value);
    m.G = m.E / (2.0 * (1.0 + g_value));
    require_finite_derived("G = E/(2(1+nu))", m.G,
                           {{keys::kBeamE, m.E}, {keys::kBeamNu, 1.0 + g_value}}, true);
    r.resolved.push_back(fmt::format("# beam.G = E/(2(1+nu)) = {}", format_exact(m.G)));
  }
  m.A = r.required(keys::kBeamA);
  m.I = r.required(keys::kBeamI);
  m.kappa = r.required(keys::kBeamKappa);
  m.m = r.required(keys::kBeamM);
  if (auto J = r.number(keys::kBeamJ)) {
    m.J = *J;
  } else if (m.A > 0) {
    m.J = m.m * m.I / m.A;
    require_finite_derived("J = m I/A", m.J,
                           {{keys::kBeamM, m.m}, {keys::kBeamI, m.I}, {keys::kBeamA, m.A}});
    r.resolved.push_back(fmt::format("# beam.J = m*I/A = {}", format_exact(m.J)));
  }
  m.N = r.number(keys::kBeamN).value_or(0.0);
  m.ks = r.required(keys::kFoundationKs);
  auto [d_kind, d_value] = r.one_of(keys::kFoundationXi, keys::kFoundationCd);
  if (d_kind == 0) {
    require_range(keys::kFoundationXi, d_value);
    m.cd = (m.m > 0 && m.ks > 0) ? m.cd_for_xi(d_value) : 0.0;
    require_finite_derived(
        "c_d = 2 xi sqrt(m k_s)", m.cd,
        {{keys::kFoundationXi, d_value}, {keys::kBeamM, m.m}, {keys::kFoundationKs, m.ks}});
  } else {
    m.cd = d_value;
  }
  validate(m);

  MovingLoad& L = c.load;
  L.F0 = r.required(keys::kLoadF0);
  L.M0 = r.number(keys::kLoadM0).value_or(0.0);
  L.v = r.required(keys::kLoadV);
  auto [w_kind, w_value] = r.one_of(keys::kLoadOmega, keys::kLoadOmegaRatio);
  if (w_kind == 0) {
    L.omega = w_value;
    validate(m, L);
  } else {
    require_range(keys::kLoadOmegaRatio, w_value);
    c.omega_ratio = w_value;
    MovingLoad probe = L;
    probe.omega = 0.0;
    validate(m, probe);
    L.omega = std::numeric_limits<double>::quiet_NaN();
  }
  read_train(r, c);
  if (const auto f = r.text(keys::kAnalyticFormulation)) c.formulation = parse_formulation(*f);
  // The modules' keys: typed here, range-checked by the module that owns them.
  for (std::size_t i = schema.own_count(); i < schema.keys().size(); ++i) {
    const OptionInfo& k = schema.keys()[i];
    if (k.text_valued()) {
      if (auto t = r.text(k.key)) c.options[k.key] = *t;
    } else if (auto x = r.number(k.key)) {
      c.options[k.key] = *x;
    }
  }
  c.resolved = std::move(r.resolved);
  return c;
}

Case parse_flat(const toml::value& root, const Schema& schema,
                const std::vector<OverrideLayer>& layers, const std::string& origin) {
  Flat flat;
  flatten(root, origin, schema, flat);
  for (std::size_t i = 0; i < layers.size(); ++i) {
    // Two layers of one name would be taken as one; the file's entries are "file".
    for (std::size_t j = 0; j < i; ++j)
      if (layers[j].origin == layers[i].origin)
        throw std::logic_error("parse_case: two override layers named " + layers[i].origin);
    for (const auto& o : layers[i].assignments) apply_override(o, layers[i], schema, flat);
  }
  return build(flat, schema, origin);
}

}  // namespace

const std::vector<OptionInfo>& case_own_keys() {
  return own_keys();
}

Case parse_case(const std::string& toml_text, const std::vector<OptionInfo>& module_keys,
                const std::vector<std::string>& overrides, const std::string& origin) {
  return parse_case_layers(toml_text, module_keys, {{"--set", overrides}}, origin);
}

Case parse_case_layers(const std::string& toml_text, const std::vector<OptionInfo>& module_keys,
                       const std::vector<OverrideLayer>& layers, const std::string& origin) {
  require_utf8(toml_text, origin);
  require_shallow(toml_text, origin);
  toml::value root;
  try {
    std::istringstream in(toml_text);
    root = toml::parse(in, origin);
  } catch (const toml::exception& e) {
    throw InputError(origin, std::string("TOML syntax error: ") + e.what());
  }
  return parse_flat(root, Schema(module_keys), layers, origin);
}

Case load_case(const std::string& path, const std::vector<OptionInfo>& module_keys,
               const std::vector<std::string>& overrides) {
  return load_case_layers(path, module_keys, {{"--set", overrides}});
}

Case load_case_layers(const std::string& path, const std::vector<OptionInfo>& module_keys,
                      const std::vector<OverrideLayer>& layers) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("CASE", fmt::format("'{}' is a directory, not a case file (TOML)", path));
  InputFile file(path, "CASE");  // never waits on a FIFO nobody writes to (core/input.hpp)
  std::istream& in = file.stream();
  // A case file is a few kB; the cap keeps a wrong path (a device, a huge file) bounded.
  constexpr std::streamsize kMaxCaseBytes = 1 << 20;
  std::string text(static_cast<std::size_t>(kMaxCaseBytes) + 1, '\0');
  in.read(text.data(), kMaxCaseBytes + 1);
  if (in.bad()) throw InputError("CASE", fmt::format("cannot read case file '{}'", path));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (static_cast<std::streamsize>(text.size()) > kMaxCaseBytes)
    throw InputError("CASE", fmt::format("'{}' is larger than 1 MiB: not a case file", path));
  return parse_case_layers(text, module_keys, layers, path);
}

}  // namespace tbeam
