#include "tbeam/fem/ida_solver.hpp"

#include <fmt/format.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cstdlib>
#include <exception>

#include "nvector_kernels.hpp"
#include "tbeam/core/error.hpp"

// SUNDIALS 6 and 7: 7 removed `realtype`, `SUNLS_SUCCESS` and
// IDASetErrHandlerFn (errors go to a handler pushed on the context) and gave
// SUNContext_Create a communicator. Everything else used here is common to both.
#if SUNDIALS_VERSION_MAJOR >= 7
#define TBEAM_SUN_SUCCESS SUN_SUCCESS
#define TBEAM_SUN_COMM_NULL SUN_COMM_NULL
#else
#define TBEAM_SUN_SUCCESS SUNLS_SUCCESS
#define TBEAM_SUN_COMM_NULL nullptr
#endif

namespace tbeam::fem {
namespace {

void check(int flag, const char* function) {
  if (flag < 0)
    throw NumericalError(fmt::format("SUNDIALS: {} failed with flag {}", function, flag));
}
template <class T>
T* check_ptr(T* p, const char* function) {
  if (!p) throw NumericalError(fmt::format("SUNDIALS: {} returned NULL", function));
  return p;
}

struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct IdaDeleter {
  void operator()(void* mem) const { IDAFree(&mem); }
};

}  // namespace

struct IdaSolver::Impl {
  CscPattern pattern;
  Residual residual;
  Jacobian jacobian;    ///< KLU mode
  LinearSolver linear;  ///< caller's-solver mode
  Weights weights;
  IdaOptions options;
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y, yp;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter> LS;
  std::unique_ptr<void, IdaDeleter> mem;
  std::exception_ptr error;  ///< first exception thrown inside a callback
  bool initialized = false;  ///< IDAInit done: later solves re-initialise
  std::string last_message;  ///< IDA's own error text, kept for the exception

#if SUNDIALS_VERSION_MAJOR >= 7
  static void on_error(int, const char* function, const char* file, const char* msg, SUNErrCode,
                       void* data, SUNContext) {
    static_cast<Impl*>(data)->last_message = fmt::format("{} ({}): {}", function, file, msg);
  }
#else
  static void on_error(int, const char* module, const char* function, char* msg, void* data) {
    static_cast<Impl*>(data)->last_message = fmt::format("{} {}: {}", module, function, msg);
  }
#endif

  /// Every C callback runs its body through here: an exception never crosses
  /// the C frames; the first one is kept and rethrown after IDASolve returns,
  /// and SUNDIALS sees `failure`.
  template <class Body>
  static int guarded(Impl* self, int failure, Body&& body) {
    try {
      body();
      return 0;
    } catch (...) {
      if (!self->error) self->error = std::current_exception();
      return failure;
    }
  }

  static int res(sunrealtype t, N_Vector yy, N_Vector ypv, N_Vector rr, void* data) {
    auto* self = static_cast<Impl*>(data);
    return guarded(self, -1, [&] {
      self->residual(t, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv), N_VGetArrayPointer(rr));
    });
  }
  static int jac(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector ypv, N_Vector, SUNMatrix J,
                 void* data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    return guarded(self, -1, [&] {
      // IDA zeroes the matrix (indexptrs included) before each call: restore the pattern.
      auto* colptr = SUNSparseMatrix_IndexPointers(J);
      auto* rowind = SUNSparseMatrix_IndexValues(J);
      std::copy(self->pattern.colptr.begin(), self->pattern.colptr.end(), colptr);
      std::copy(self->pattern.rowind.begin(), self->pattern.rowind.end(), rowind);
      self->jacobian(t, cj, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv),
                     SUNSparseMatrix_Data(J));
    });
  }
  // Caller's-solver mode: an opaque SUNMatrix stands for J; its "Jacobian
  // evaluation" is linear.setup, and a direct SUNLinearSolver calls linear.solve.
  static int setup_user(sunrealtype t, sunrealtype cj, N_Vector, N_Vector, N_Vector, SUNMatrix,
                        void* data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    return guarded(self, -1, [&] { self->linear.setup(t, cj); });
  }
  static SUNMatrix_ID matrix_id(SUNMatrix) {
    return SUNMATRIX_CUSTOM;
  }
  static int matrix_zero(SUNMatrix) {
    return 0;
  }  // nothing stored
  static void matrix_destroy(SUNMatrix A) {
    SUNMatFreeEmpty(A);
  }
  static SUNLinearSolver_Type solver_type(SUNLinearSolver) {
    return SUNLINEARSOLVER_DIRECT;
  }
  static int solver_setup(SUNLinearSolver, SUNMatrix) {
    return 0;
  }  // done in setup_user
  static int solver_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
    auto* self = static_cast<Impl*>(S->content);
    const int flag = guarded(self, SUNLS_PACKAGE_FAIL_UNREC, [&] {
      self->linear.solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
    });
    return flag == 0 ? TBEAM_SUN_SUCCESS : flag;
  }
  static int solver_free(SUNLinearSolver S) {
    S->content = nullptr;  // the Impl, not owned
    SUNLinSolFreeEmpty(S);
    return 0;
  }

  static int ewt(N_Vector yy, N_Vector w, void* data) {
    auto* self = static_cast<Impl*>(data);
    return guarded(self, -1, [&] { self->weights(N_VGetArrayPointer(yy), N_VGetArrayPointer(w)); });
  }

  // The context, the two state vectors and IDA's memory, common to both modes.
  Impl(Residual r, Weights w, IdaOptions o, sunindextype n)
      : residual(std::move(r)), weights(std::move(w)), options(o) {
    Impl& s = *this;
    SUNContext context = nullptr;
    check(SUNContext_Create(TBEAM_SUN_COMM_NULL, &context), "SUNContext_Create");
    s.ctx.reset(context);
    s.y.reset(check_ptr(N_VNew_Serial(n, context), "N_VNew_Serial"));
    s.yp.reset(check_ptr(N_VNew_Serial(n, context), "N_VNew_Serial"));
    // Fused vector operations (linear combinations in one pass) and compiled
    // kernels: IDA's own vector work is a third of a step on the FE beam. IDA's
    // internal vectors are cloned from y and inherit both.
    check(N_VEnableFusedOps_Serial(s.y.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
    check(N_VEnableFusedOps_Serial(s.yp.get(), SUNTRUE), "N_VEnableFusedOps_Serial");
    if (s.options.fast_vector_ops) {
      install_fast_serial_ops(s.y.get());
      install_fast_serial_ops(s.yp.get());
    }
    s.mem.reset(check_ptr(IDACreate(context), "IDACreate"));
  }
};

IdaSolver::IdaSolver(CscPattern pattern, Residual residual, Jacobian jacobian, Weights weights,
                     IdaOptions options)
    : impl_(std::make_unique<Impl>(std::move(residual), std::move(weights), options, pattern.n)) {
  Impl& s = *impl_;
  s.pattern = std::move(pattern);
  s.jacobian = std::move(jacobian);
  const auto n = static_cast<sunindextype>(s.pattern.n);
  const auto nnz = static_cast<sunindextype>(s.pattern.rowind.size());
  SUNContext ctx = s.ctx.get();
  s.A.reset(check_ptr(SUNSparseMatrix(n, n, nnz, CSC_MAT, ctx), "SUNSparseMatrix"));
  s.LS.reset(check_ptr(SUNLinSol_KLU(s.y.get(), s.A.get(), ctx), "SUNLinSol_KLU"));
}

IdaSolver::IdaSolver(int n, Residual residual, LinearSolver linear, Weights weights,
                     IdaOptions options)
    : impl_(std::make_unique<Impl>(std::move(residual), std::move(weights), options, n)) {
  Impl& s = *impl_;
  s.linear = std::move(linear);
  SUNContext ctx = s.ctx.get();
  SUNMatrix A = check_ptr(SUNMatNewEmpty(ctx), "SUNMatNewEmpty");
  A->ops->getid = &Impl::matrix_id;
  A->ops->zero = &Impl::matrix_zero;
  A->ops->destroy = &Impl::matrix_destroy;
  s.A.reset(A);
  SUNLinearSolver LS = check_ptr(SUNLinSolNewEmpty(ctx), "SUNLinSolNewEmpty");
  LS->content = &s;
  LS->ops->gettype = &Impl::solver_type;
  LS->ops->setup = &Impl::solver_setup;
  LS->ops->solve = &Impl::solver_solve;
  LS->ops->free = &Impl::solver_free;
  s.LS.reset(LS);
}

IdaSolver::~IdaSolver() = default;

IdaStats IdaSolver::solve(double t0, const std::vector<double>& y0, const std::vector<double>& yp0,
                          const std::vector<double>& outputs, const Observer& observer,
                          double init_step, const std::function<bool()>& stop) {
  Impl& s = *impl_;
  void* mem = s.mem.get();
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(s.y.get()));
  std::copy(yp0.begin(), yp0.end(), N_VGetArrayPointer(s.yp.get()));
  if (s.initialized) {  // a second solve starts afresh from (t0, y0, yp0)
    check(IDAReInit(mem, t0, s.y.get(), s.yp.get()), "IDAReInit");
  } else {
    check(IDAInit(mem, &Impl::res, t0, s.y.get(), s.yp.get()), "IDAInit");
    s.initialized = true;
  }
  check(IDASetUserData(mem, &s), "IDASetUserData");
#if SUNDIALS_VERSION_MAJOR >= 7
  check(SUNContext_PushErrHandler(s.ctx.get(), &Impl::on_error, &s), "SUNContext_PushErrHandler");
#else
  check(IDASetErrHandlerFn(mem, &Impl::on_error, &s), "IDASetErrHandlerFn");
#endif
  check(IDAWFtolerances(mem, &Impl::ewt), "IDAWFtolerances");
  check(IDASetLinearSolver(mem, s.LS.get(), s.A.get()), "IDASetLinearSolver");
  check(IDASetJacFn(mem, s.linear.solve ? &Impl::setup_user : &Impl::jac), "IDASetJacFn");
  check(IDASetMaxOrd(mem, s.options.max_order), "IDASetMaxOrd");
  check(IDASetMaxNumSteps(mem, s.options.max_steps_between_outputs), "IDASetMaxNumSteps");
  check(IDASetDeltaCjLSetup(mem, s.options.delta_cj_lsetup), "IDASetDeltaCjLSetup");
  if (s.options.max_step > 0) check(IDASetMaxStep(mem, s.options.max_step), "IDASetMaxStep");
  const double first_step = init_step > 0 ? init_step : s.options.init_step;
  check(IDASetInitStep(mem, std::max(first_step, 0.0)), "IDASetInitStep");  // 0: IDA's estimate
  s.error = nullptr;
  double t = t0;
  for (double tout : outputs) {
    const int flag = IDASolve(mem, tout, &t, s.y.get(), s.yp.get(), IDA_NORMAL);
    if (s.error) std::rethrow_exception(s.error);
    if (flag < 0) {
      char* name = IDAGetReturnFlagName(flag);  // malloc'd by SUNDIALS
      const std::string flag_name = name ? name : "?";
      std::free(name);
      throw NumericalError(
          fmt::format("IDASolve failed with flag {} ({}) at t = {} s (asked for {} s): {}", flag,
                      flag_name, t, tout, s.last_message));
    }
    observer(t, N_VGetArrayPointer(s.y.get()), N_VGetArrayPointer(s.yp.get()));
    if (stop && stop()) break;
  }
  IdaStats st;
  check(IDAGetNumSteps(mem, &st.steps), "IDAGetNumSteps");
  check(IDAGetNumResEvals(mem, &st.residual_evals), "IDAGetNumResEvals");
  check(IDAGetNumJacEvals(mem, &st.jacobian_evals), "IDAGetNumJacEvals");
  check(IDAGetNumLinSolvSetups(mem, &st.linear_setups), "IDAGetNumLinSolvSetups");
  check(IDAGetNumNonlinSolvIters(mem, &st.nonlinear_iters), "IDAGetNumNonlinSolvIters");
  check(IDAGetNumNonlinSolvConvFails(mem, &st.nonlinear_conv_fails),
        "IDAGetNumNonlinSolvConvFails");
  check(IDAGetNumErrTestFails(mem, &st.error_test_fails), "IDAGetNumErrTestFails");
  check(IDAGetLastOrder(mem, &st.last_order), "IDAGetLastOrder");
  check(IDAGetLastStep(mem, &st.last_step), "IDAGetLastStep");
  return st;
}

}  // namespace tbeam::fem
