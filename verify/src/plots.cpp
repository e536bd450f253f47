#include "tbeam/verify/plots.hpp"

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

std::string plots_dir() {
  const char* env = std::getenv("TBEAM_PLOTS_DIR");
  if (env && *env) return env;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = (exe.parent_path() / TBEAM_PLOTS_FROM_BIN).lexically_normal();
    if (fs::is_regular_file(beside / "verify_report.py", ec)) return beside.string();
  }
  return TBEAM_PLOTS_INSTALLED;
}

std::string verify_plot_script() {
  return plots_dir() + "/verify_report.py";
}

std::string paper_figures_script() {
  return plots_dir() + "/paper_figures.py";
}

std::string sweep_plot_script() {
  return plots_dir() + "/sweep_map.py";
}

}  // namespace tbeam::verify
