// tbeam/fem/plan_log.hpp — what the planner says about its choices: a list of
// entries, each a note (how a default was chosen) or a warning (a choice the
// user should know is risky), with the case key it concerns.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tbeam::fem {

enum class PlanEntryKind { note, warning };

struct PlanEntry {
  PlanEntryKind kind = PlanEntryKind::note;
  std::string key;  ///< the case key the entry is about ("fem.h", "foundation.xi", …)
  std::string text;
};

/// The planner's entries in the order it made its choices.
class PlanLog {
 public:
  void note(std::string key, std::string text) {
    entries_.push_back({PlanEntryKind::note, std::move(key), std::move(text)});
  }
  void warn(std::string key, std::string text) {
    entries_.push_back({PlanEntryKind::warning, std::move(key), std::move(text)});
  }
  void append(const PlanLog& other) {
    entries_.insert(entries_.end(), other.entries_.begin(), other.entries_.end());
  }
  const std::vector<PlanEntry>& entries() const { return entries_; }
  /// The texts of one kind, in order (FemSetup::notes, FemSetup::warnings).
  std::vector<std::string> texts(PlanEntryKind kind) const {
    std::vector<std::string> out;
    for (const auto& e : entries_)
      if (e.kind == kind) out.push_back(e.text);
    return out;
  }
  /// The first entry of `kind` about `key`, or nullptr.
  const PlanEntry* find(PlanEntryKind kind, const std::string& key) const {
    for (const auto& e : entries_)
      if (e.kind == kind && e.key == key) return &e;
    return nullptr;
  }

 private:
  std::vector<PlanEntry> entries_;
};

}  // namespace tbeam::fem
