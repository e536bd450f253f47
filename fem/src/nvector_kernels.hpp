// fem/src/nvector_kernels.hpp — compiled (-O2) replacements for the hot
// operations of SUNDIALS' serial N_Vector.
//
// Why: Debian 12's libsundials 6.4.1+dfsg1-3 is built without optimisation
// (its object code is frame-pointer -O0 code: every loop variable lives on the
// stack), and N_VWrmsNorm_Serial sums its squares twice, because it passes the
// sum through the SUNRsqrt macro, which evaluates its argument twice. On the FE beam
// those vector loops were ~50 % of an IDA step (perf, 4326 DOFs). SUNDIALS lets
// a user supply any N_Vector operation through the public ops table
// (sundials_nvector.h); install_fast_serial_ops() points the hot entries of a
// serial vector at the functions here. Vectors IDA clones from it inherit the
// table. Each function computes what the SUNDIALS documentation says the
// operation computes. Reductions use four partial sums, so they differ from
// SUNDIALS' sequential sum by round-off only; tests/fem/test_nvector_kernels
// checks each entry against the library's own.
#pragma once

#include <sundials/sundials_nvector.h>

namespace tbeam::fem {

/// Replace the hot operations of serial vector `v` (N_VNew_Serial) in place. Call
/// after N_VEnableFusedOps_Serial, before the vector is cloned. Throws
/// std::invalid_argument if `v` is not a serial vector.
void install_fast_serial_ops(N_Vector v);

}  // namespace tbeam::fem
