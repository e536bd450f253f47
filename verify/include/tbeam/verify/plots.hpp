// tbeam/verify/plots.hpp — the one way tbeam runs its matplotlib scripts.
//
// The script runs as a child process (fork + exec, no shell, so no quoting)
// that dies with tbeam: PR_SET_PDEATHSIG sends it SIGTERM when tbeam ends,
// even by kill -9, so no PNG is written after tbeam has gone. The interpreter
// is $TBEAM_PYTHON, else the python3 found at configure time. The scripts are
// found in $TBEAM_PLOTS_DIR when it is set, else in the first of these that
// holds all three: beside the running executable in ../share/tbeam/plots (the
// layout of both the build tree and an install prefix), the install prefix's
// share/tbeam/plots. No path of the source tree is compiled in.
#pragma once

#include <string>
#include <vector>

namespace tbeam::verify {

/// Runs `python script args…`; true when it exited 0. `shown` receives the
/// command line for messages (an empty `script`, not found: the reason).
bool run_plot_script(const std::string& script, const std::vector<std::string>& args,
                     std::string* shown = nullptr);

/// The folder the plot scripts are found in (above); empty when none holds them.
std::string plots_dir();
/// Empty when plots_dir() found the scripts, else why not (where it looked).
std::string plots_missing_reason();
/// The report/convergence plot script (plots/verify_report.py); empty if not found.
std::string verify_plot_script();
/// The paper-figures script (plots/paper_figures.py).
std::string paper_figures_script();
/// The sweep maps script (plots/sweep_map.py).
std::string sweep_plot_script();

}  // namespace tbeam::verify
