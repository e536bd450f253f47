// bench/fem_cost.hpp — `bench_fem cost`: the cost model of tbeam/fem/cost.hpp
// against measured FE time, and its constants refitted from the same runs.
#pragma once

namespace tbeam::bench {

/// Runs the calibration set, prints measured, predicted and their ratio per
/// run, then the least-squares constants beside the compiled-in ones.
int run_cost_calibration();

}  // namespace tbeam::bench
