// fem/src/plan/decided.hpp — what a planning rule returns: its value and what it
// says about it (a note, a warning), which plan() collects in order.
#pragma once

#include <utility>

#include "tbeam/fem/plan_log.hpp"

namespace tbeam::fem::planning {

template <class T>
struct Decided {
  T value{};
  PlanLog log;
};

/// The decision's value, its entries appended to `log`.
template <class T>
T take(Decided<T> d, PlanLog& log) {
  log.append(d.log);
  return std::move(d.value);
}

}  // namespace tbeam::fem::planning
