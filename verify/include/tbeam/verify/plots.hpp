// tbeam/verify/plots.hpp — the one way tbeam runs its matplotlib scripts.
//
// The script runs as a child process (fork + exec, no shell, so no quoting)
// that dies with tbeam: PR_SET_PDEATHSIG sends it SIGTERM when tbeam ends,
// even by kill -9, so no PNG is written after tbeam has gone. The interpreter
// is $TBEAM_PYTHON, else the python3 found at configure time. The scripts are
// found in $TBEAM_PLOTS_DIR, else beside the running executable in
// ../share/tbeam/plots (the layout of both the build tree and an install
// prefix), else in the install prefix's share/tbeam/plots.
#pragma once

#include <string>
#include <vector>

namespace tbeam::verify {

/// Runs `python script args…`; true when it exited 0. `shown` receives the
/// command line for messages.
bool run_plot_script(const std::string& script, const std::vector<std::string>& args,
                     std::string* shown = nullptr);

/// The folder the plot scripts are found in (above).
std::string plots_dir();
/// The report/convergence plot script (plots/verify_report.py).
std::string verify_plot_script();
/// The paper-figures script (plots/paper_figures.py).
std::string paper_figures_script();
/// The sweep maps script (plots/sweep_map.py).
std::string sweep_plot_script();

}  // namespace tbeam::verify
