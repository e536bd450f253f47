#include "tbeam/core/output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "tbeam/core/error.hpp"

namespace tbeam {
namespace {

namespace fs = std::filesystem;

std::string errno_text() {
  return errno != 0 ? std::strerror(errno) : "unknown error";
}

/// Runs `writer` on an ofstream opened on `target`, checking every stage;
/// failures are reported against `user_path`.
void write_stream(const std::string& target, const std::string& user_path,
                  const std::function<void(std::ostream&)>& writer) {
  errno = 0;
  std::ofstream out(target, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(user_path, "cannot open for writing (" + errno_text() + ")");
  writer(out);
  errno = 0;
  out.flush();
  if (!out) throw IoError(user_path, "write failed (" + errno_text() + ")");
  out.close();
  if (!out) throw IoError(user_path, "close failed (" + errno_text() + ")");
}

}  // namespace

std::string format_exact(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

void write_output(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  if (path == "-") {
    writer(std::cout);
    std::cout.flush();
    if (!std::cout) throw IoError("standard output", "write failed (" + errno_text() + ")");
    return;
  }
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;  // follows links
  if (exists && S_ISDIR(st.st_mode)) throw IoError(path, "is a directory");
  if (exists && !S_ISREG(st.st_mode)) {
    // A device, FIFO or socket (or a link to one): written in place, never replaced.
    write_stream(path, path, writer);
    return;
  }
  // A regular file or a new name; through a link, the link's target is replaced.
  std::string target = path;
  struct stat lst {};
  if (exists && ::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
    target = fs::canonical(path).string();
  const std::string tmp = fmt::format("{}.tmp.{}", target, ::getpid());
  try {
    write_stream(tmp, path, writer);
    if (std::rename(tmp.c_str(), target.c_str()) != 0)
      throw IoError(path, "cannot move the finished file into place (" + errno_text() + ")");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void check_output_file(const std::string& path, const std::string& flag) {
  if (path == "-") return;
  if (path.empty()) throw InputError(flag, "the output path is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode))
      throw InputError(flag, fmt::format("'{}' is a directory; give a file name", path));
    if (::access(path.c_str(), W_OK) != 0)
      throw InputError(flag, fmt::format("'{}' is not writable ({})", path, errno_text()));
    if (!S_ISREG(st.st_mode)) return;  // written in place
  }
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(flag,
                     fmt::format("'{}': directory '{}' does not exist", path, parent.string()));
  if (::access(parent.c_str(), W_OK) != 0)
    throw InputError(flag, fmt::format("'{}': directory '{}' is not writable ({})", path,
                                       parent.string(), errno_text()));
}

void check_output_dir(const std::string& dir, const std::string& flag) {
  if (dir.empty()) throw InputError(flag, "the output directory is empty");
  std::error_code ec;
  fs::path p = dir;
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec))
      throw InputError(flag, fmt::format("'{}' exists and is not a directory", dir));
    if (::access(p.c_str(), W_OK) != 0)
      throw InputError(flag, fmt::format("directory '{}' is not writable ({})", dir, errno_text()));
    return;
  }
  // The nearest existing ancestor must be a writable directory.
  fs::path a = fs::absolute(p, ec).parent_path();
  while (!a.empty() && !fs::exists(a, ec) && a != a.root_path()) a = a.parent_path();
  if (!fs::is_directory(a, ec))
    throw InputError(flag,
                     fmt::format("cannot create '{}': '{}' is not a directory", dir, a.string()));
  if (::access(a.c_str(), W_OK) != 0)
    throw InputError(flag, fmt::format("cannot create '{}': '{}' is not writable ({})", dir,
                                       a.string(), errno_text()));
}

void finish_stdout() {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (failed) throw IoError("standard output", "write failed (" + errno_text() + ")");
}

void CsvTable::add_row(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error(fmt::format("CsvTable: row has {} values, table has {} columns",
                                       row.size(), columns_.size()));
  data_.insert(data_.end(), row.begin(), row.end());
}

void CsvTable::write(std::ostream& out) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
  out << '\n';
  const std::size_t nc = columns_.size();
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t c = 0; c < nc; ++c) out << (c ? "," : "") << format_exact(data_[r * nc + c]);
    out << '\n';
  }
}

void CsvTable::write(const std::string& path) const {
  write_output(path, [this](std::ostream& out) { write(out); });
}

}  // namespace tbeam
