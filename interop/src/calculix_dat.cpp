// interop/src/calculix_dat.cpp — ccx's .dat displacement blocks as an FE
// history, with the deck's coordinates and sets (calculix_results.hpp).
#include <fmt/format.h>

#include <cctype>
#include <istream>
#include <limits>
#include <map>

#include "calculix_deck_reader.hpp"
#include "calculix_text.hpp"
#include "tbeam/interop/calculix_results.hpp"
#include "text_input.hpp"

namespace tbeam::interop {

using namespace detail;

ExternalHistory read_calculix_dat(std::istream& in, const std::string& path, std::istream& deck,
                                  const std::string& deck_path, const CalculixRunInfo& info) {
  const Deck d = read_deck(deck, deck_path);
  check_deck_increment(d, info.dt, deck_path, calculix_run_info_path(path));
  std::map<std::string, std::vector<long>> set_cache;
  NodalSeries series;
  std::string line;
  long lineno = 0, header_line = 0;
  double t = std::numeric_limits<double>::quiet_NaN();
  // ccx's layout: a header, a blank line, the rows, a blank line.
  enum class In { start, disp_head, disp_rows, after, other } state = In::start;
  const std::vector<long>* expected = nullptr;
  std::string set;
  std::vector<long> ids;
  const auto end_block = [&] {
    check_block_nodes(ids, *expected, at_line(path, header_line), set);
    ids.clear();
  };
  while (next_line(in, line, path, lineno)) {
    const std::string where = at_line(path, lineno);
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) {
      if (state == In::disp_rows) end_block(), state = In::after;
      continue;
    }
    const bool header = std::isalpha(static_cast<unsigned char>(line[first]));
    if (header && state != In::disp_rows) {
      if (state == In::disp_head) end_block();  // a displacement block without rows
      state = In::other;
      if (line.compare(first, 13, "displacements") != 0) continue;
      const auto at = line.rfind(" and time");
      const auto s = line.find(" for set ");
      if (at == std::string::npos || s == std::string::npos || s > at)
        throw bad(where, "a displacement header without 'for set NAME and time T'");
      t = snapped_time(line.substr(at + 9), info.dt, where);
      const std::string name = upper(detail::trimmed(line.substr(s + 9, at - s - 9)));
      auto cached = set_cache.find(name);
      if (cached == set_cache.end())
        cached = set_cache.emplace(name, set_nodes(d, name, deck_path)).first;
      expected = &cached->second;
      set = fmt::format("the deck's set {}", name);
      header_line = lineno;
      state = In::disp_head;
      continue;
    }
    if (state == In::other) continue;
    if (state == In::start || state == In::after)
      throw bad(where, "a line outside any block (a block is a header, a blank line, its rows)");
    const auto cells = detail::blank_fields(line);
    if (cells.size() != 4)
      throw bad(where, fmt::format("expected a displacement row 'id vx vy vz' (4 fields; a block "
                                   "ends with a blank line), found {} field(s)",
                                   cells.size()));
    const long id = node_id(cells[0], where);
    const auto v = ccx_values({cells.begin() + 1, cells.end()}, where, 2);
    check_listed(id, *expected, where, set);
    ids.push_back(id);
    series.first_line.emplace(t, header_line);
    series.add(t, id, 0, v[1], where);
    state = In::disp_rows;
  }
  if (in.bad()) throw bad(path, "read error");
  if (state == In::disp_head || state == In::disp_rows) end_block();
  check_time_set(series.first_line, info, path);
  trim_to_run(series, info, path);
  return assemble(series, d.x_of, info, false, false, path);
}

}  // namespace tbeam::interop
