// tbeam/core/options.hpp — an options struct's case keys, each declared once.
//
// A module declares every case key of its options struct in one table, one
// entry per field: the key, the field, the allowed range (or the choices of an
// enum), the unit, the help text, and — for a field whose default the module
// chooses from the case — how it is chosen. From that one declaration come
//   * the case-file parser's list of known keys and their types (`info`),
//   * filling the struct from a case, range-checked, naming the key (`fill`),
//   * checking a struct built in code (`check`),
//   * the generated key reference (docs/case-files.md, `tbeam keys`).
// Adding a key is one entry here and the field it fills. The models are
// deal.II's ParameterHandler::add_parameter with Patterns::Selection, and
// Ceres' Solver::Options::IsValid with its StringTo…Type choices.
//
// Rules that tie several fields together (a window that contains x1 = 0, a
// time step that fits the run) stay in the module's own check, after this one.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "tbeam/core/error.hpp"

namespace tbeam {

/// A case value as read: a number, or text (for choices and free text).
using OptionValue = std::variant<double, std::string>;
/// Full key ("fem.h") → value.
using OptionValues = std::map<std::string, OptionValue>;

/// number_list: a TOML array of numbers (the case's own train keys).
enum class OptionKind { number, integer, choice, text, number_list };

/// What a case key is: for the parser (its kind), errors and the reference.
struct OptionInfo {
  std::string key;  ///< "section.key", a contract: added to, never renamed
  OptionKind kind = OptionKind::number;
  std::string unit;                  ///< "m", "1/s", … or empty
  std::string help;                  ///< what it means
  std::string allowed;               ///< allowed range or values, as errors print them
  std::string default_text;          ///< the default, or how the module chooses it; empty: required
  std::vector<std::string> choices;  ///< the allowed names (a choice, or a text list of them)
  std::string exclusive_with;        ///< the other key of an "exactly one of" pair
  bool text_valued() const { return kind == OptionKind::choice || kind == OptionKind::text; }
};

/// An OptionInfo with the fields every key has (choices, exclusive_with empty).
inline OptionInfo option_info(std::string key, OptionKind kind, std::string unit, std::string help,
                              std::string allowed, std::string default_text) {
  OptionInfo k;
  k.key = std::move(key);
  k.kind = kind;
  k.unit = std::move(unit);
  k.help = std::move(help);
  k.allowed = std::move(allowed);
  k.default_text = std::move(default_text);
  return k;
}

/// An interval of the real line, each end open or closed.
struct Interval {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = true, hi_open = true;
  static Interval open(double lo, double hi) { return {lo, hi, true, true}; }
  static Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Interval closed_open(double lo, double hi) { return {lo, hi, false, true}; }
  static Interval open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  /// "(0, inf)", "[1e-12, 1)".
  std::string text() const;
};

/// The default of a number the module chooses from the case.
inline constexpr double kAutomatic = std::numeric_limits<double>::quiet_NaN();

/// One allowed name of an enum-valued key.
template <class E>
struct Choice {
  const char* name;
  E value;
};

/// The name of `value` in `choices` ("?" if absent, which a table never builds).
template <class E>
const char* choice_name(const Choice<E>* first, const Choice<E>* last, E value) {
  for (const auto* c = first; c != last; ++c)
    if (c->value == value) return c->name;
  return "?";
}
template <class E, std::size_t N>
const char* choice_name(const Choice<E> (&choices)[N], E value) {
  return choice_name(choices, choices + N, value);
}

/// "\"ida\", \"newmark\"".
std::string quoted_list(const std::vector<std::string>& names);

/// The value named `name` in `choices`, or nullopt (a file read back names
/// one, or is not what tbeam wrote).
template <class E, std::size_t N>
std::optional<E> find_choice(const Choice<E> (&choices)[N], const std::string& name) {
  for (const auto& c : choices)
    if (name == c.name) return c.value;
  return std::nullopt;
}

/// The names of a choice table, in its order (a flag's allowed values).
template <class E, std::size_t N>
std::vector<std::string> choice_names(const Choice<E> (&choices)[N]) {
  std::vector<std::string> names;
  for (const auto& c : choices) names.emplace_back(c.name);
  return names;
}

/// The value named `name` among [first, last); InputError(field) naming the
/// allowed values otherwise.
template <class E>
E choice_value(const Choice<E>* first, const Choice<E>* last, const std::string& name,
               const std::string& field) {
  std::vector<std::string> names;
  for (const auto* c = first; c != last; ++c) {
    if (name == c->name) return c->value;
    names.emplace_back(c->name);
  }
  throw InputError(
      field, fmt::format("'{}' is not allowed; allowed values: {}", name, quoted_list(names)));
}
template <class E, std::size_t N>
E choice_value(const Choice<E> (&choices)[N], const std::string& name, const std::string& field) {
  return choice_value(choices, choices + N, name, field);
}

/// "Phi,M": the names whose flag is set, comma-separated, in `names`' order.
template <std::size_t N>
std::string subset_text(const std::array<const char*, N>& names, const std::array<bool, N>& on) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i)
    if (on[i]) out += (out.empty() ? "" : ",") + std::string(names[i]);
  return out;
}

/// The flags of `text`, a comma-separated list of names from `names` (blanks
/// around a name ignored): each name at most once, at least one. InputError
/// naming `key` and the allowed names otherwise.
template <std::size_t N>
std::array<bool, N> subset_value(const std::array<const char*, N>& names, const std::string& text,
                                 const std::string& key) {
  const std::vector<std::string> allowed(names.begin(), names.end());
  const std::string rule = fmt::format(
      "a comma-separated list of one or more of {}, each at most once", quoted_list(allowed));
  std::array<bool, N> on{};
  std::size_t from = 0;
  bool any = false;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    std::string item = text.substr(from, comma - from);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    const auto at = std::find(allowed.begin(), allowed.end(), item);
    if (at == allowed.end())
      throw InputError(key, fmt::format("'{}' is not allowed ('{}' is not one of the names); "
                                        "allowed: {}",
                                        text, item, rule));
    const auto i = static_cast<std::size_t>(at - allowed.begin());
    if (on[i])
      throw InputError(key, fmt::format("'{}' is not allowed ('{}' is listed twice); allowed: {}",
                                        text, item, rule));
    on[i] = any = true;
    from = comma + 1;
  }
  if (!any) throw InputError(key, fmt::format("'{}' is not allowed; allowed: {}", text, rule));
  return on;
}

/// The shortest decimal that reads back to `x`, in exponent form outside
/// 0.001 … 99999 ("2e10", "1e-5"): exact, and readable in errors and docs.
std::string option_number_text(double x);

template <class O>
class OptionTable {
 public:
  /// A real number in `allowed`. A non-empty `automatic` says how the module
  /// chooses the value when the key is omitted; the field's default is then
  /// kAutomatic (NaN) and NaN stays allowed in `check`.
  OptionTable& number(std::string key, std::function<double&(O&)> field, Interval allowed,
                      std::string unit, std::string help, std::string automatic = {}) {
    O defaults{};
    const double d = field(defaults);
    OptionInfo info =
        option_info(std::move(key), OptionKind::number, std::move(unit), std::move(help),
                    allowed.text(), std::isnan(d) ? std::move(automatic) : option_number_text(d));
    const bool may_be_auto = std::isnan(d);
    Entry e{info, {}, {}, {}};
    e.set = [field, key = info.key](const OptionValue& v, O& o) { field(o) = as_number(key, v); };
    e.text = [field](const O& o) {
      O copy = o;
      return option_number_text(field(copy));
    };
    e.check = [field, allowed, may_be_auto, key = info.key](const O& o) {
      O copy = o;
      const double x = field(copy);
      if (may_be_auto && std::isnan(x)) return;
      if (!allowed.contains(x))
        throw InputError(key, fmt::format("allowed range {}{}; got {}", allowed.text(),
                                          may_be_auto ? ", or omitted for automatic" : "",
                                          option_number_text(x)));
    };
    entries_.push_back(std::move(e));
    return *this;
  }
  OptionTable& number(std::string key, double O::*field, Interval allowed, std::string unit,
                      std::string help, std::string automatic = {}) {
    return number(
        std::move(key), [field](O& o) -> double& { return o.*field; }, allowed, std::move(unit),
        std::move(help), std::move(automatic));
  }

  /// An integer in [lo, hi]. `special` is a value outside [lo, hi] meaning
  /// `special_text`: with Special::settable a case may give it (0 = automatic);
  /// with Special::default_only it is only the field's default (key omitted).
  enum class Special { settable, default_only };
  OptionTable& integer(std::string key, int O::*field, int lo, int hi, std::string help,
                       std::optional<int> special = {}, std::string special_text = {},
                       Special special_kind = Special::settable) {
    const bool settable = special && special_kind == Special::settable;
    std::string allowed = fmt::format("[{}, {}]", lo, hi);
    if (settable) allowed += fmt::format(", or {}", *special);
    O defaults{};
    const bool special_default = special && defaults.*field == *special;
    OptionInfo info = option_info(
        std::move(key), OptionKind::integer, "", std::move(help), allowed,
        special_default ? (settable ? fmt::format("{} ({})", *special, special_text) : special_text)
                        : std::to_string(defaults.*field));
    Entry e{info, {}, {}, {}};
    e.text = [field](const O& o) { return std::to_string(o.*field); };
    e.set = [field, key = info.key, allowed, lo, hi, special, settable](const OptionValue& v,
                                                                        O& o) {
      const double x = as_number(key, v);
      const bool ok = x == std::floor(x) && ((x >= lo && x <= hi) || (settable && x == *special));
      if (!ok)
        throw InputError(key, fmt::format("must be an integer, allowed range {}; got {}", allowed,
                                          option_number_text(x)));
      o.*field = static_cast<int>(x);
    };
    e.check = [field, key = info.key, allowed, lo, hi, special](const O& o) {
      const int x = o.*field;
      if (!(x >= lo && x <= hi) && !(special && x == *special))
        throw InputError(key,
                         fmt::format("must be an integer, allowed range {}; got {}", allowed, x));
    };
    entries_.push_back(std::move(e));
    return *this;
  }

  /// One of the names in `choices`, stored as its enum value.
  template <class E, std::size_t N>
  OptionTable& choice(std::string key, E O::*field, const Choice<E> (&choices)[N],
                      std::string help) {
    std::vector<Choice<E>> list(choices, choices + N);
    std::vector<std::string> names;
    for (const auto& c : list) names.emplace_back(c.name);
    O defaults{};
    OptionInfo info =
        option_info(std::move(key), OptionKind::choice, "", std::move(help), quoted_list(names),
                    fmt::format("\"{}\"", choice_name(choices, defaults.*field)));
    info.choices = names;
    Entry e{info, {}, {}, {}};
    e.text = [field, list](const O& o) {
      return fmt::format("\"{}\"", choice_name(list.data(), list.data() + list.size(), o.*field));
    };
    e.set = [field, list, key = info.key, allowed = info.allowed](const OptionValue& v, O& o) {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) throw InputError(key, fmt::format("must be a string, one of {}", allowed));
      o.*field = choice_value(list.data(), list.data() + list.size(), *s, key);
    };
    e.check = [](const O&) {};  // an enum holds only its values
    entries_.push_back(std::move(e));
    return *this;
  }

  /// A subset of `names`, given as a comma-separated list (subset_value) and
  /// stored as one flag per name; at least one set.
  template <std::size_t N>
  OptionTable& subset(std::string key, std::array<bool, N> O::*field,
                      const std::array<const char*, N>& names, std::string help) {
    const std::vector<std::string> list(names.begin(), names.end());
    O defaults{};
    OptionInfo info =
        option_info(std::move(key), OptionKind::text, "", std::move(help),
                    fmt::format("a comma-separated list of one or more of {}, each at most once",
                                quoted_list(list)),
                    fmt::format("\"{}\"", subset_text(names, defaults.*field)));
    info.choices = list;
    Entry e{info, {}, {}, {}};
    e.text = [field, names](const O& o) {
      return fmt::format("\"{}\"", subset_text(names, o.*field));
    };
    e.set = [field, names, key = info.key, allowed = info.allowed](const OptionValue& v, O& o) {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) throw InputError(key, fmt::format("must be a string, {}", allowed));
      o.*field = subset_value(names, *s, key);
    };
    e.check = [field, key = info.key, allowed = info.allowed](const O& o) {
      const auto& on = o.*field;
      if (std::none_of(on.begin(), on.end(), [](bool b) { return b; }))
        throw InputError(key, fmt::format("lists no name; allowed: {}", allowed));
    };
    entries_.push_back(std::move(e));
    return *this;
  }

  /// The declared keys, in declaration order.
  std::vector<OptionInfo> info() const {
    std::vector<OptionInfo> out;
    for (const auto& e : entries_) out.push_back(e.info);
    return out;
  }

  /// Sets every declared field whose key is in `values` (other keys are not
  /// this table's), then checks every field's range.
  void fill(const OptionValues& values, O& o) const {
    for (const auto& e : entries_)
      if (auto it = values.find(e.info.key); it != values.end()) e.set(it->second, o);
    check(o);
  }

  /// "key = value (default D)" for every field of `o` that differs from the
  /// field's default, in declaration order (a report says when a result was
  /// reached under settings other than the documented ones).
  std::vector<std::string> differences(const O& o) const {
    const O defaults{};
    std::vector<std::string> out;
    for (const auto& e : entries_) {
      const std::string now = e.text(o), was = e.text(defaults);
      if (now != was)
        out.push_back(fmt::format("{} = {} (default {})", e.info.key, now, e.info.default_text));
    }
    return out;
  }

  /// Throws InputError naming the first field out of its declared range.
  void check(const O& o) const {
    for (const auto& e : entries_) e.check(o);
  }

 private:
  struct Entry {
    OptionInfo info;
    std::function<void(const OptionValue&, O&)> set;
    std::function<void(const O&)> check;
    std::function<std::string(const O&)> text;  ///< the field's value as a case gives it
  };
  static double as_number(const std::string& key, const OptionValue& v) {
    if (const auto* x = std::get_if<double>(&v)) return *x;
    throw InputError(key, "must be a number");
  }
  std::vector<Entry> entries_;
};

}  // namespace tbeam
