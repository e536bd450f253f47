// interop/src/calculix_frd.cpp — ccx's ASCII .frd results as an FE history
// (calculix_results.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <map>

#include "calculix_text.hpp"
#include "tbeam/interop/calculix_format.hpp"
#include "tbeam/interop/calculix_results.hpp"
#include "text_input.hpp"

namespace tbeam::interop {
namespace {

using namespace detail;

/// ".frd" fixed-width data row: " -1", the id (I10), then exactly `values`
/// E12.5 values.
struct FrdRow {
  long id;
  std::vector<double> value;
};

FrdRow frd_row(const std::string& line, std::size_t values, const std::string& where) {
  if (line.size() != 13 + 12 * values)
    throw bad(where, fmt::format("a data row of this block is \" -1\", a 10-character node id and "
                                 "{} values of 12 characters ({} characters); this line has {}",
                                 values, 13 + 12 * values, line.size()));
  std::vector<std::string> cells;
  for (std::size_t k = 0; k < values; ++k) cells.push_back(line.substr(13 + 12 * k, 12));
  return {node_id(line.substr(3, 10), where), ccx_values(cells, where, 2)};
}

/// Node coordinates of the .frd's node block ("    2C"): once, each id once.
void add_frd_node(std::map<long, double>& x_of, const FrdRow& r, const std::string& where) {
  if (static_cast<double>(x_of.size()) >= kMaxCalculixEntries)
    throw bad(where, fmt::format("more than {:g} nodes", kMaxCalculixEntries));
  if (!x_of.emplace(r.id, r.value[0]).second)
    throw bad(where, fmt::format("node {} is given twice in the node block", r.id));
}

/// With the deck's coordinates (14 digits) the .frd's (6 digits) are checked
/// and replaced: a mismatch means the results are not this deck's.
void use_deck_coordinates(std::map<long, double>& x_of, const std::map<long, double>& deck,
                          const std::string& path, const std::string& deck_path) {
  for (auto& [id, x] : x_of) {
    const auto it = deck.find(id);
    if (it == deck.end()) continue;  // a node of the results' mesh that is not the deck's
    if (!(std::abs(it->second - x) <= 1e-5 * std::max(1.0, std::abs(x))))  // E12.5: 5e-6
      throw bad(path, fmt::format("node {} is at x = {} m in the results and at {} m in {}: "
                                  "the results are not this deck's",
                                  id, x, it->second, deck_path));
    x = it->second;
  }
}

/// One block of a .frd: the node block ("    2C"), the element block
/// ("    3C"), or a result block ("  100C" header, " -4" name, " -5"
/// components, " -1" rows, " -3" end). `count` is the rows its header declares.
struct FrdBlock {
  enum class Kind { none, nodes, elements, header, disp, forces, other } kind = Kind::none;
  long header_line = 0, count = 0, rows = 0;
  std::vector<long> ids;  ///< the rows' nodes (blocks read)
};

}  // namespace

ExternalHistory read_calculix_frd(std::istream& in, const std::string& path,
                                  const CalculixRunInfo& info, const std::map<long, double>* deck,
                                  const std::string& deck_path,
                                  const std::vector<long>* output_set) {
  using Kind = FrdBlock::Kind;
  std::map<long, double> x_of;
  NodalSeries series;
  const auto [m_col, m_sign] = force_column(info.M_component);
  const auto [v_col, v_sign] = force_column(info.V_component);
  const bool forces = m_col >= 0 || v_col >= 0;
  std::string line;
  long lineno = 0, node_blocks = 0;
  double t = std::numeric_limits<double>::quiet_NaN();
  FrdBlock b;
  // The deck's output set, else the first block read's: every block read lists them.
  std::vector<long> result_nodes = output_set ? *output_set : std::vector<long>();
  std::string result_set =
      output_set ? fmt::format("the output set of {}'s *NODE FILE", deck_path) : std::string();
  const auto declared = [&](std::size_t at, const std::string& where) {
    if (line.size() < at + 12) throw bad(where, "a block header without its count (I12)");
    return whole_number(line.substr(at, 12), where, "a count");
  };
  while (next_line(in, line, path, lineno)) {
    const std::string where = at_line(path, lineno);
    const std::string opened = at_line(path, b.header_line);
    if (b.kind == Kind::header) {  // "  100C" is followed by its " -4"
      if (line.rfind(" -4", 0) != 0)
        throw bad(where, fmt::format("expected the \" -4\" line of the result block opened at {}",
                                     opened));
      const std::string name = line.size() > 5 ? line.substr(5, 8) : "";
      b.kind = name.rfind("DISP", 0) == 0               ? Kind::disp
               : name.rfind("STRESS", 0) == 0 && forces ? Kind::forces
                                                        : Kind::other;
      continue;
    }
    if (b.kind != Kind::none) {
      const bool result = b.kind == Kind::disp || b.kind == Kind::forces || b.kind == Kind::other;
      if (line.rfind(" -3", 0) == 0 && detail::trimmed(line) == "-3") {
        if (b.kind == Kind::disp || b.kind == Kind::forces) {
          if (b.ids.empty()) throw bad(opened, "a result block without rows");
          if (result_nodes.empty()) {
            result_nodes = b.ids;
            std::sort(result_nodes.begin(), result_nodes.end());
            result_set = fmt::format("the first result block read ({})", opened);
          }
          check_block_nodes(b.ids, result_nodes, opened, result_set);
        }
        if (b.rows != b.count)
          throw bad(where, fmt::format("the block opened at {} has {} rows, its header declares "
                                       "{} (every node at every time)",
                                       opened, b.rows, b.count));
        b = FrdBlock{};
      } else if (line.rfind(" -5", 0) == 0 && result && b.rows == 0) {
        // a component line before the rows
      } else if (line.rfind(" -2", 0) == 0 && (b.kind == Kind::elements || b.kind == Kind::other)) {
        // an element's nodes, a continuation of a row not read
      } else if (line.rfind(" -1", 0) == 0) {
        if (static_cast<double>(++b.rows) > kMaxCalculixEntries)
          throw bad(where, fmt::format("more than {:g} rows in one block", kMaxCalculixEntries));
        if (b.kind == Kind::nodes) {
          add_frd_node(x_of, frd_row(line, 3, where), where);
        } else if (b.kind == Kind::disp || b.kind == Kind::forces) {
          const FrdRow r =
              frd_row(line, b.kind == Kind::disp ? 3 : kCalculixForceNames.size(), where);
          if (!x_of.count(r.id))
            throw bad(where, fmt::format("node {} is not in the node block", r.id));
          if (!result_nodes.empty()) check_listed(r.id, result_nodes, where, result_set);
          b.ids.push_back(r.id);
          series.first_line.emplace(t, b.header_line);
          if (b.kind == Kind::disp) {
            series.add(t, r.id, 0, r.value[1], where);
          } else {
            if (m_col >= 0)
              series.add(t, r.id, 1, m_sign * r.value[static_cast<std::size_t>(m_col)], where);
            if (v_col >= 0)
              series.add(t, r.id, 2, v_sign * r.value[static_cast<std::size_t>(v_col)], where);
          }
        }
      } else {
        throw bad(where,
                  fmt::format("neither a data row (\" -1\"){} nor the \" -3\" end of the "
                              "block opened at {}",
                              result ? ", a \" -5\" component line before the rows" : "", opened));
      }
      continue;
    }
    if (line.rfind("    2C", 0) == 0) {
      if (++node_blocks > 1) throw bad(where, "a second node block (one mesh per file)");
      b = {Kind::nodes, lineno, declared(24, where), 0, {}};
    } else if (line.rfind("    3C", 0) == 0) {
      b = {Kind::elements, lineno, declared(24, where), 0, {}};
    } else if (line.rfind("  100C", 0) == 0) {
      if (line.size() < 24) throw bad(where, "a result header without a time");
      t = snapped_time(line.substr(12, 12), info.dt, where);
      b = {Kind::header, lineno, declared(24, where), 0, {}};
    } else if (line.rfind(" -", 0) == 0) {
      throw bad(where,
                "a data or framing line outside any block (a block's header line is "
                "missing or corrupt)");
    }
  }
  if (in.bad()) throw bad(path, "read error");
  if (b.kind != Kind::none)
    throw bad(path, fmt::format("the file ends inside the block opened at {} (no \" -3\")",
                                at_line(path, b.header_line)));
  if (x_of.empty()) throw bad(path, "no node block (\"    2C\"): not an ASCII .frd of ccx");
  if (deck) use_deck_coordinates(x_of, *deck, path, deck_path);
  check_time_set(series.first_line, info, path);
  trim_to_run(series, info, path);
  return assemble(series, x_of, info, m_col >= 0, v_col >= 0, path);
}

}  // namespace tbeam::interop
