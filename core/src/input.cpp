#include "tbeam/core/input.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ext/stdio_filebuf.h>

#include "tbeam/core/error.hpp"

namespace tbeam {
namespace {

const char* kind_of(mode_t mode) {
  return S_ISDIR(mode)    ? "a directory"
         : S_ISFIFO(mode) ? "a FIFO"
         : S_ISCHR(mode)  ? "a character device"
         : S_ISBLK(mode)  ? "a block device"
         : S_ISSOCK(mode) ? "a socket"
                          : "not a regular file";
}

/// Closes the descriptor however the read ends.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::optional<std::string> read_regular_file_if_present(const std::string& path,
                                                        std::size_t max_bytes,
                                                        const std::string& field) {
  // O_NONBLOCK: opening a FIFO with no writer returns at once instead of
  // waiting for one; the fstat below then refuses it.
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) {
    if (errno == ENOENT) return std::nullopt;
    throw InputError(field, fmt::format("cannot open '{}' ({})", path, std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    throw InputError(field, fmt::format("cannot read '{}' ({})", path, std::strerror(errno)));
  if (!S_ISREG(st.st_mode))
    throw InputError(field,
                     fmt::format("'{}' is {}, not a regular file", path, kind_of(st.st_mode)));
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    throw InputError(field, fmt::format("'{}' is {} bytes, larger than the {} this file can be",
                                        path, st.st_size, max_bytes));
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  // A file that grows while it is read is read to max_bytes + 1, then refused.
  for (;;) {
    if (got == text.size()) {
      if (text.size() > max_bytes) break;
      text.resize(std::min(max_bytes + 1, text.size() + 4096));
    }
    const ssize_t n = ::read(f.fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw InputError(field, fmt::format("cannot read '{}' ({})", path, std::strerror(errno)));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  if (got > max_bytes)
    throw InputError(
        field, fmt::format("'{}' is larger than the {} bytes this file can be", path, max_bytes));
  return text;
}

struct InputFile::Impl {
  explicit Impl(int fd) : buf(fd, std::ios::in), in(&buf) {}
  __gnu_cxx::stdio_filebuf<char> buf;  ///< owns (closes) the descriptor
  std::istream in;
};

InputFile::InputFile(const std::string& path, const std::string& field, bool regular_only) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw InputError(field, fmt::format("cannot open '{}' ({})", path, std::strerror(errno)));
  struct stat st {};
  const bool ok = ::fstat(fd, &st) == 0;
  const bool refused =
      !ok || (!S_ISREG(st.st_mode) && (regular_only || S_ISDIR(st.st_mode) || S_ISBLK(st.st_mode)));
  const int flags = ::fcntl(fd, F_GETFL);
  if (refused || flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    const int err = errno;
    ::close(fd);
    if (!ok || !refused)
      throw InputError(field, fmt::format("cannot read '{}' ({})", path, std::strerror(err)));
    throw InputError(field,
                     fmt::format("'{}' is {}, not a regular file", path, kind_of(st.st_mode)));
  }
  try {
    impl_ = std::make_unique<Impl>(fd);
  } catch (...) {
    ::close(fd);
    throw;
  }
}

InputFile::~InputFile() = default;

std::istream& InputFile::stream() {
  return impl_->in;
}

std::string read_regular_file(const std::string& path, std::size_t max_bytes,
                              const std::string& field) {
  auto text = read_regular_file_if_present(path, max_bytes, field);
  if (!text) throw InputError(field, fmt::format("'{}' does not exist", path));
  return *text;
}

}  // namespace tbeam
