// interop/src/calculix_deck_reader.hpp — the parts of a ccx deck (.inp) the
// readers need: node coordinates, node sets, and the *NODE FILE set. Private
// to interop.
#pragma once

#include <istream>
#include <map>
#include <string>
#include <vector>

namespace tbeam::interop::detail {

/// What a deck's node sets are made of (*NODE, NSET=; *NSET, NSET= with ids,
/// earlier sets' names, or GENERATE ranges first, last[, step]).
struct SetItem {
  long first = 0, last = 0, step = 1;
  std::string set;  ///< another set's name, instead of a range
  long line = 0;
};

/// A *DYNAMIC step's increment (the first value of its data line) and the
/// line it is on.
struct DynamicIncrement {
  double dt = 0.0;
  long line = 0;
};

struct Deck {
  std::map<long, double> x_of;
  std::map<std::string, std::vector<SetItem>> sets;
  std::string node_file_set;  ///< NSET= of the *NODE FILE line: the nodes a .frd lists
  std::vector<DynamicIncrement> increments;  ///< every *DYNAMIC step's, in deck order
};

/// The exported deck prints dt to 14 significant digits (≤ 5e-14 relative):
/// a *DYNAMIC increment further than this from the run information's dt is
/// another run's.
inline constexpr double kDeckIncrementTolerance = 1e-12;

/// Every *DYNAMIC increment of the deck must be the run information's dt
/// (within kDeckIncrementTolerance): InputError naming the deck's line, both
/// values and `info_path` otherwise.
void check_deck_increment(const Deck& d, double dt, const std::string& deck_path,
                          const std::string& info_path);

/// The deck's *NODE lines (each id once) and its node sets; *INCLUDE is refused.
Deck read_deck(std::istream& deck, const std::string& deck_path);

/// The deck's nodes of set `name`, sorted, each once (ids of no *NODE left
/// out). Bounded: kMaxCalculixEntries ids visited, sets nested 32 deep.
std::vector<long> set_nodes(const Deck& d, const std::string& name, const std::string& deck_path);

}  // namespace tbeam::interop::detail
