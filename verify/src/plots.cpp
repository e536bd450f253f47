#include "tbeam/verify/plots.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace tbeam::verify {

bool run_plot_script(const std::string& script, const std::vector<std::string>& args,
                     std::string* shown) {
  const char* env = std::getenv("TBEAM_PYTHON");
  const std::string python = env ? env : TBEAM_PYTHON;
  std::vector<std::string> argv_s = {python, script};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  if (shown) {
    shown->clear();
    for (const auto& a : argv_s) *shown += (shown->empty() ? "" : " ") + a;
  }
  if (script.empty()) {
    if (shown) *shown = plots_missing_reason();
    return false;
  }
  if (python.empty()) return false;
  std::fflush(nullptr);  // nothing buffered may be written twice by the child
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

namespace {

constexpr const char* kScripts[] = {"verify_report.py", "paper_figures.py", "sweep_map.py"};

/// Where the scripts are looked for, in order (plots.hpp).
std::vector<std::string> candidates() {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  const char* env = std::getenv("TBEAM_PLOTS_DIR");
  if (env && *env) return {env};  // given: the only place looked in
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path() / TBEAM_PLOTS_FROM_BIN).lexically_normal().string());
  dirs.emplace_back(TBEAM_PLOTS_INSTALLED);
  return dirs;
}

bool holds_every_script(const std::string& dir) {
  std::error_code ec;
  for (const char* s : kScripts)
    if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / s, ec)) return false;
  return true;
}

std::string script(const char* name) {
  const std::string dir = plots_dir();
  return dir.empty() ? std::string() : dir + "/" + name;
}

}  // namespace

std::string plots_dir() {
  for (const auto& d : candidates())
    if (holds_every_script(d)) return d;
  return "";
}

std::string plots_missing_reason() {
  if (!plots_dir().empty()) return "";
  std::string looked;
  for (const auto& d : candidates()) looked += (looked.empty() ? "" : ", ") + d;
  return fmt::format(
      "the plot scripts were not found in {} (set TBEAM_PLOTS_DIR to the folder "
      "holding verify_report.py)",
      looked);
}

std::string verify_plot_script() {
  return script("verify_report.py");
}

std::string paper_figures_script() {
  return script("paper_figures.py");
}

std::string sweep_plot_script() {
  return script("sweep_map.py");
}

}  // namespace tbeam::verify
