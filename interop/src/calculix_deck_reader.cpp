// interop/src/calculix_deck_reader.cpp — node coordinates and node sets of a
// ccx deck (calculix_deck_reader.hpp).
#include "calculix_deck_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "calculix_text.hpp"
#include "tbeam/interop/calculix_results.hpp"
#include "text_input.hpp"

namespace tbeam::interop {
namespace detail {
namespace {

/// The keyword of a deck line ("*NODE, NSET=…" → "NODE"), upper case, no blanks.
std::string deck_keyword(const std::string& line) {
  std::string key =
      line.substr(1, line.find(',') == std::string::npos ? std::string::npos : line.find(',') - 1);
  key.erase(std::remove(key.begin(), key.end(), ' '), key.end());
  std::transform(key.begin(), key.end(), key.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return key;
}

/// A keyword line's parameters after the keyword ("NSET=NOUT", "GENERATE"),
/// upper case, without blanks: name → value ("" for a flag).
std::map<std::string, std::string> deck_parameters(const std::string& line) {
  std::map<std::string, std::string> p;
  std::stringstream ss(line);
  std::string item;
  std::getline(ss, item, ',');  // the keyword
  while (std::getline(ss, item, ',')) {
    item.erase(
        std::remove_if(item.begin(), item.end(), [](unsigned char c) { return std::isspace(c); }),
        item.end());
    const auto eq = item.find('=');
    p[upper(item.substr(0, eq))] = eq == std::string::npos ? "" : upper(item.substr(eq + 1));
  }
  return p;
}

/// The nodes of set `name` appended to `out`; `visited` counts every item
/// against kMaxCalculixEntries.
void collect_set(const Deck& d, const std::string& name, const std::string& deck_path,
                 std::vector<long>& out, long& visited, int depth) {
  const auto it = d.sets.find(name);
  if (it == d.sets.end())
    throw bad(deck_path, fmt::format("the node set {} is not defined in the deck", name));
  if (depth > 32) throw bad(deck_path, fmt::format("node set {} nested deeper than 32", name));
  for (const auto& item : it->second) {
    // Every item counts, a set reference too: sets that name each other
    // twice over would otherwise visit 2^depth items at no cost.
    if (static_cast<double>(++visited) > kMaxCalculixEntries)
      throw bad(deck_path,
                fmt::format("node set {} has more than {:g} entries", name, kMaxCalculixEntries));
    if (!item.set.empty()) {
      collect_set(d, item.set, at_line(deck_path, item.line), out, visited, depth + 1);
      continue;
    }
    for (auto n = d.x_of.lower_bound(item.first); n != d.x_of.end() && n->first <= item.last; ++n) {
      if (static_cast<double>(++visited) > kMaxCalculixEntries)
        throw bad(deck_path,
                  fmt::format("node set {} has more than {:g} entries", name, kMaxCalculixEntries));
      if ((n->first - item.first) % item.step == 0) out.push_back(n->first);
    }
  }
}

}  // namespace

Deck read_deck(std::istream& deck, const std::string& deck_path) {
  Deck d;
  std::string line;
  long lineno = 0, items = 0;
  enum class In { other, nodes, nset, generate, dynamic } state = In::other;
  std::vector<SetItem>* set = nullptr;
  const auto add = [&](SetItem item, const std::string& where) {
    if (static_cast<double>(++items) > kMaxCalculixEntries)
      throw bad(where, fmt::format("more than {:g} node-set entries", kMaxCalculixEntries));
    item.line = lineno;
    set->push_back(std::move(item));
  };
  while (next_line(deck, line, deck_path, lineno)) {
    if (line.rfind("**", 0) == 0) continue;
    const std::string where = at_line(deck_path, lineno);
    if (!line.empty() && line[0] == '*') {
      const std::string key = deck_keyword(line);
      if (key == "INCLUDE")
        throw bad(where, "*INCLUDE is not followed: give the nodes in the deck");
      const auto p = deck_parameters(line);
      const auto name = p.find("NSET");
      if (key == "NODEFILE" && name != p.end()) d.node_file_set = name->second;
      state = key == "DYNAMIC" ? In::dynamic : In::other;
      if (key == "NODE" || key == "NSET") {
        state = key == "NODE" ? In::nodes : p.count("GENERATE") ? In::generate : In::nset;
        set = name == p.end() || name->second.empty() ? nullptr : &d.sets[name->second];
        if (key == "NSET" && !set) throw bad(where, "*NSET without NSET=<name>");
      }
      continue;
    }
    if (state == In::other || line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(detail::trimmed(cell));
    if (!cells.empty() && cells.back().empty()) cells.pop_back();  // a trailing comma
    if (state == In::dynamic) {                                    // "dt, t_step[, dt_min, dt_max]"
      if (cells.empty()) throw bad(where, "a *DYNAMIC data line is 'dt, t_step[, …]'");
      d.increments.push_back({detail::finite_number(cells[0], where), lineno});
      state = In::other;
    } else if (state == In::nodes) {
      if (cells.size() < 2) throw bad(where, "a *NODE line is 'id, x[, y, z]'");
      const long id = node_id(cells[0], where);
      if (static_cast<double>(d.x_of.size()) >= kMaxCalculixEntries)
        throw bad(where, fmt::format("more than {:g} nodes", kMaxCalculixEntries));
      if (!d.x_of.emplace(id, detail::finite_number(cells[1], where)).second)
        throw bad(where, fmt::format("node {} is defined twice", id));
      if (set) add({id, id, 1, "", 0}, where);
    } else if (state == In::generate) {
      if (cells.size() != 2 && cells.size() != 3)
        throw bad(where, "a *NSET, GENERATE line is 'first, last[, step]'");
      SetItem r{node_id(cells[0], where), node_id(cells[1], where),
                cells.size() == 3 ? node_id(cells[2], where) : 1, "", 0};
      if (r.last < r.first || r.step < 1)
        throw bad(where, "a *NSET, GENERATE range needs first <= last and step >= 1");
      add(r, where);
    } else {
      for (const auto& c : cells) {
        if (!c.empty() && std::isalpha(static_cast<unsigned char>(c[0]))) {
          add({0, 0, 1, upper(c), 0}, where);
        } else {
          const long id = node_id(c, where);
          add({id, id, 1, "", 0}, where);
        }
      }
    }
  }
  if (d.x_of.empty()) throw bad(deck_path, "no *NODE lines in the deck");
  return d;
}

void check_deck_increment(const Deck& d, double dt, const std::string& deck_path,
                          const std::string& info_path) {
  for (const auto& inc : d.increments)
    if (!(std::abs(inc.dt - dt) <= kDeckIncrementTolerance * std::abs(dt)))
      throw bad(at_line(deck_path, inc.line),
                fmt::format("the *DYNAMIC increment is {} s, the run information {} gives dt = "
                            "{} s: the deck and its run information are of different runs "
                            "(export both again, or give the deck's fixed increment as dt)",
                            inc.dt, info_path, dt));
}

std::vector<long> set_nodes(const Deck& d, const std::string& name, const std::string& deck_path) {
  std::vector<long> ids;
  long visited = 0;
  collect_set(d, name, deck_path, ids, visited, 0);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.empty())
    throw bad(deck_path, fmt::format("the node set {} has no nodes of the deck", name));
  return ids;
}

}  // namespace detail

std::map<long, double> read_deck_nodes(std::istream& deck, const std::string& deck_path) {
  return detail::read_deck(deck, deck_path).x_of;
}

}  // namespace tbeam::interop
