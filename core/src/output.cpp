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
  return errno != 0 ? std::strerror(errno)
                    : "the system refused the data: a full disk or a file-size limit?";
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

/// `path`, or the file a symbolic link at `path` points to (followed to the
/// end, existing or not).
std::string link_target(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {     // exists: the kernel follows the links
    std::error_code ec;                     // (also /proc's magic ones, e.g. /dev/stdout)
    if (!S_ISREG(st.st_mode)) return path;  // a device, FIFO, directory: used as given
    const auto canonical = fs::canonical(path, ec);
    return ec ? path : canonical.string();
  }
  fs::path p = path;  // missing, or a dangling link: follow it to where it points
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) return p.string();
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  throw IoError(path, "too many levels of symbolic links");
}

/// Creates and removes a file in `dir`: the only check of writability that
/// holds as root and on special file systems (/proc), where access() says yes.
std::string probe_directory(const fs::path& dir) {
  const fs::path probe = dir / fmt::format(".tbeam-probe-{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return errno_text();
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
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
  // A regular file or a new name; through a link (even a dangling one) the
  // link's target is written and the link kept.
  const std::string target = link_target(path);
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
  const std::string target = link_target(path);
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode))
      throw InputError(flag, fmt::format("'{}' is a directory; give a file name", path));
    if (!S_ISREG(st.st_mode)) {  // a device or FIFO: written in place
      if (::access(target.c_str(), W_OK) != 0)
        throw InputError(flag, fmt::format("'{}' is not writable ({})", path, errno_text()));
      if (S_ISFIFO(st.st_mode)) {  // a FIFO nobody reads would block the write for ever
        const int fd = ::open(target.c_str(), O_WRONLY | O_NONBLOCK);
        if (fd < 0 && errno == ENXIO)
          throw InputError(flag, fmt::format("'{}' is a FIFO with no reader", path));
        if (fd >= 0) ::close(fd);
      }
      return;
    }
  }
  fs::path parent = fs::path(target).parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(flag,
                     fmt::format("'{}': directory '{}' does not exist", path, parent.string()));
  if (const auto why = probe_directory(parent); !why.empty())
    throw InputError(
        flag, fmt::format("'{}': cannot create files in '{}' ({})", path, parent.string(), why));
}

void check_output_dir(const std::string& dir, const std::string& flag) {
  if (dir.empty()) throw InputError(flag, "the output directory is empty");
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(dir, ec)) && !fs::exists(dir, ec))
    throw InputError(flag, fmt::format("'{}' is a symbolic link to a missing directory", dir));
  const fs::path p = link_target(dir);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec))
      throw InputError(flag, fmt::format("'{}' exists and is not a directory", dir));
    if (const auto why = probe_directory(p); !why.empty())
      throw InputError(flag, fmt::format("cannot create files in '{}' ({})", dir, why));
    return;
  }
  // The nearest existing ancestor must be a directory we can create in.
  fs::path a = fs::absolute(p, ec).parent_path();
  while (!a.empty() && !fs::exists(a, ec) && a != a.root_path()) a = a.parent_path();
  if (!fs::is_directory(a, ec))
    throw InputError(flag,
                     fmt::format("cannot create '{}': '{}' is not a directory", dir, a.string()));
  if (const auto why = probe_directory(a); !why.empty())
    throw InputError(
        flag, fmt::format("cannot create '{}': not writable in '{}' ({})", dir, a.string(), why));
}

void check_distinct_paths(const std::vector<std::pair<std::string, std::string>>& outputs,
                          const std::vector<std::pair<std::string, std::string>>& inputs) {
  auto key = [](const std::string& path) {  // links followed, dangling ones too
    std::error_code ec;
    const auto k = fs::weakly_canonical(fs::absolute(link_target(path), ec), ec);
    return ec ? path : k.string();
  };
  auto special = [](const std::string& path) {
    struct stat st {};
    return path == "-" || (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode));
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [flag, path] = outputs[i];
    if (path.empty() || special(path)) continue;
    for (const auto& [in_flag, in_path] : inputs)
      if (!in_path.empty() && key(in_path) == key(path))
        throw InputError(flag, fmt::format("'{}' is the {} being read: writing it would destroy "
                                           "the input",
                                           path, in_flag));
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].second.empty() && key(outputs[j].second) == key(path))
        throw InputError(flag, fmt::format("'{}' is also given to {}: one output would replace "
                                           "the other",
                                           path, outputs[j].first));
  }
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
