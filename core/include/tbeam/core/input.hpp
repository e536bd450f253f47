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

}  // namespace tbeam
