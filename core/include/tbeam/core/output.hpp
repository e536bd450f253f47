// tbeam/core/output.hpp — machine-readable output that other tools rely on.
//
// Numbers are written round-trip exact: the shortest decimal string that reads
// back to the same double (fmt's default "{}" for double, Ryu/Dragonbox based).
//
// Where output goes (write_output):
//  * "-" is standard output;
//  * a regular file (or a path that does not exist yet) is written to a
//    temporary file beside it and renamed into place, so a failed run never
//    leaves a half-written file; a symbolic link to a regular file keeps the
//    link and replaces its target;
//  * anything else — a character device (/dev/null, /dev/stdout), a FIFO, a
//    socket, or a link to one — is written in place: replacing it would damage
//    the system or the pipe the user set up.
// Every write, the flush and the close are checked; a failure throws IoError
// naming the path the user gave.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace tbeam {

/// Shortest round-trip representation of a double ("nan"/"inf" for non-finite).
std::string format_exact(double value);

/// Writes the text produced by `writer` to `path` as described above.
/// If `writer` throws, nothing is left at a regular-file `path` and the exception propagates.
void write_output(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// Checks, before any computation, that `path` can be written as an output
/// file: "-", an existing writable non-directory, or a new name in an existing
/// writable directory. Throws InputError(flag, …) naming the path otherwise.
void check_output_file(const std::string& path, const std::string& flag);
/// Checks that `dir` is an existing writable directory or can be created
/// (its nearest existing ancestor is a writable directory). InputError(flag, …).
void check_output_dir(const std::string& dir, const std::string& flag);

/// Throws InputError(flag, …) when an output path (flag, path) is an input's
/// path or another output's (after links are followed); "-" and special files
/// (devices, FIFOs) are exempt.
void check_distinct_paths(const std::vector<std::pair<std::string, std::string>>& outputs,
                          const std::vector<std::pair<std::string, std::string>>& inputs);

/// Flushes standard output and throws IoError("standard output", …) if any
/// write to it failed (a full disk, a closed descriptor).
void finish_stdout();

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
