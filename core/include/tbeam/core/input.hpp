// tbeam/core/input.hpp — reading a file tbeam takes as data (a sweep
// directory's manifest and point results, a points table, a study's runs).
//
// One rule for all of them: the file is a regular file (links followed) of at
// most `max_bytes`. A FIFO, a device or a directory where a file is expected
// is refused before it is read: opening a FIFO with no writer, or reading
// /dev/zero, would block or never end. The file is opened non-blocking and
// checked on the open descriptor (fstat), so what is read is what was checked.
#pragma once

#include <cstddef>
#include <istream>
#include <memory>
#include <optional>
#include <string>

namespace tbeam {

/// The whole text of `path`. InputError(field, …) naming the path when it
/// does not exist, is not a regular file, is larger than `max_bytes` or
/// cannot be read.
std::string read_regular_file(const std::string& path, std::size_t max_bytes,
                              const std::string& field);

/// The same, but std::nullopt when nothing is at `path` (a result not yet
/// written); everything else that is not a readable regular file of at most
/// `max_bytes` is still an InputError.
std::optional<std::string> read_regular_file_if_present(const std::string& path,
                                                        std::size_t max_bytes,
                                                        const std::string& field);

/// A file read as a stream (a case, another code's results), opened so that
/// opening never waits: non-blocking, checked on the descriptor (fstat), then
/// read blocking. A FIFO no process writes to then reads as empty at once
/// (instead of open() waiting for a writer for ever); one with a writer (a
/// shell's `<(…)`) and a character device are left to the reader's own
/// bounds. A directory or a block device is refused, InputError(field, …)
/// naming the path; with `regular_only` (files read twice or by date: ccx's
/// results and deck) anything but a regular file is.
class InputFile {
 public:
  InputFile(const std::string& path, const std::string& field, bool regular_only = false);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  std::istream& stream();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tbeam
