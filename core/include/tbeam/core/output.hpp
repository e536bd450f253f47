// tbeam/core/output.hpp — machine-readable output that other tools rely on.
//
// Numbers are written round-trip exact: the shortest decimal string that reads
// back to the same double (fmt's default "{}" for double, Ryu/Dragonbox based).
// Files are written to "<path>.tmp.<pid>" and renamed into place, so a failed
// run never leaves a half-written file behind. Path "-" means standard output.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace tbeam {

/// Shortest round-trip representation of a double ("nan"/"inf" for non-finite).
std::string format_exact(double value);

/// Writes the text produced by `writer` to `path` atomically (or to stdout for "-").
/// If `writer` throws, nothing is left at `path` and the exception propagates.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// A CSV table: one header row, then rows of doubles written round-trip exact.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void add_row(const std::vector<double>& row);
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return data_.size() / columns_.size(); }
  double at(std::size_t row, std::size_t col) const { return data_[row * columns_.size() + col]; }
  void write(std::ostream& out) const;
  void write(const std::string& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace tbeam
