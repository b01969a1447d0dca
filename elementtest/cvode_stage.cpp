#include "elementtest/cvode_stage.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace geo::elementtest {

using models::Branch;
using models::Status;

void SolverStats::add(const SolverStats& o) {
  steps += o.steps;
  rhs_evals += o.rhs_evals;
  rhs_evals_jacobian += o.rhs_evals_jacobian;
  jac_evals += o.jac_evals;
  nonlin_iters += o.nonlin_iters;
  nonlin_conv_fails += o.nonlin_conv_fails;
  err_test_fails += o.err_test_fails;
  root_evals += o.root_evals;
  switches += o.switches;
}

SundialsContext::SundialsContext() {
  if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
}

SundialsContext::~SundialsContext() { SUNContext_Free(&ctx_); }

namespace {

using Data = CvodeStage::CallbackData;

/// CVODE right-hand side: 0 ok, 1 recoverable (CVODE cuts the step), -1 unrecoverable.
int rhs_fn(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  Data& d = *static_cast<Data*>(user);
  d.ode->evaluate(t, N_VGetArrayPointer(y), d.mode, d.ev);
  switch (d.ev.status) {
    case Status::ok:
      d.ode->rates_to_vector(d.ev, N_VGetArrayPointer(ydot));
      return 0;
    case Status::reduce_step:
      d.rhs_message = d.ev.message;
      return 1;
    case Status::failed:
      break;
  }
  d.rhs_message = d.ev.message;
  d.fatal = true;
  return -1;
}

/// Root functions: the loading indicator in the current mode (when enabled), then the strain
/// limit (when enabled).
int root_fn(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  Data& d = *static_cast<Data*>(user);
  int k = 0;
  if (d.indicator_root) {
    d.ode->evaluate(t, N_VGetArrayPointer(y), d.mode, d.ev, false);
    if (d.ev.status != Status::ok) {
      d.rhs_message = "loading indicator: " + d.ev.message;
      return -1;
    }
    g[k++] = d.ev.rates.loading_indicator;
  }
  if (d.strain_limit > 0.0) {
    models::State s;
    Mat3 F;
    d.ode->unpack(t, N_VGetArrayPointer(y), s, F);
    g[k++] = d.strain_limit - max_log_strain(F);
  }
  return 0;
}

/// CVodeGetReturnFlagName allocates its result with malloc.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "?";
  std::free(name);
  return s;
}

void error_fn(int, const char*, const char* function, char* msg, void* user) {
  Data& d = *static_cast<Data*>(user);
  d.cvode_message = std::string(function ? function : "CVODE") + ": " + (msg ? msg : "");
}

}  // namespace

double max_log_strain(const Mat3& F) {
  const Eigen::SelfAdjointEigenSolver<Mat3> es(F * F.transpose(), Eigen::EigenvaluesOnly);
  const auto& l = es.eigenvalues();  // squared stretches
  if (!(l.minCoeff() > 0.0)) return HUGE_VAL;
  return 0.5 * std::max(std::abs(std::log(l.minCoeff())), std::abs(std::log(l.maxCoeff())));
}

CvodeStage::CvodeStage(SundialsContext& ctx, const PointOde& ode, const IntegratorOptions& options,
                       const std::vector<double>& atol, double t0, const std::vector<double>& y0,
                       double t_end, Branch mode, bool roots, double strain_limit)
    : ode_(ode), options_(options), t_(t0), t_end_(t_end), roots_(roots || strain_limit > 0.0) {
  const sunindextype n = ode.size();
  data_.ode = &ode;
  data_.mode = mode;
  data_.indicator_root = roots;
  data_.strain_limit = strain_limit;
  y_ = N_VNew_Serial(n, ctx.get());
  atol_ = N_VNew_Serial(n, ctx.get());
  for (sunindextype i = 0; i < n; ++i) {
    NV_Ith_S(y_, i) = y0[i];
    NV_Ith_S(atol_, i) = atol[i];
  }
  mem_ = CVodeCreate(CV_BDF, ctx.get());
  if (!mem_) throw std::runtime_error("CVodeCreate failed");
  check(CVodeSetErrHandlerFn(mem_, error_fn, &data_), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem_, rhs_fn, t0, y_), "CVodeInit");
  check(CVodeSetUserData(mem_, &data_), "CVodeSetUserData");
  check(CVodeSVtolerances(mem_, options.rtol, atol_), "CVodeSVtolerances");
  A_ = SUNDenseMatrix(n, n, ctx.get());
  LS_ = SUNLinSol_Dense(y_, A_, ctx.get());
  check(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(mem_, options.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxStep(mem_, options.max_step_fraction * (t_end - t0)), "CVodeSetMaxStep");
  check(CVodeSetStopTime(mem_, t_end), "CVodeSetStopTime");
  if (roots_) {
    init_roots();
    check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
  }
}

int CvodeStage::n_roots() const {
  return (data_.indicator_root ? 1 : 0) + (data_.strain_limit > 0.0 ? 1 : 0);
}

void CvodeStage::init_roots() {
  check(CVodeRootInit(mem_, n_roots(), root_fn), "CVodeRootInit");
  int dir[2] = {data_.mode == Branch::plastic ? -1 : +1, -1};
  if (!data_.indicator_root) dir[0] = -1;  // only the strain limit (falling through 0)
  check(CVodeSetRootDirection(mem_, dir), "CVodeSetRootDirection");
}

CvodeStage::~CvodeStage() {
  if (mem_) CVodeFree(&mem_);
  if (LS_) SUNLinSolFree(LS_);
  if (A_) SUNMatDestroy(A_);
  if (y_) N_VDestroy(y_);
  if (atol_) N_VDestroy(atol_);
}

void CvodeStage::check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string(what) + " failed: " + flag_name(flag) +
                             (data_.cvode_message.empty() ? "" : " (" + data_.cvode_message + ")"));
}

const double* CvodeStage::y() const { return N_VGetArrayPointer(y_); }

void CvodeStage::collect(SolverStats& s) const {
  long v = 0;
  if (CVodeGetNumSteps(mem_, &v) == CV_SUCCESS) s.steps += v;
  if (CVodeGetNumRhsEvals(mem_, &v) == CV_SUCCESS) s.rhs_evals += v;
  if (CVodeGetNumLinRhsEvals(mem_, &v) == CV_SUCCESS) s.rhs_evals_jacobian += v;
  if (CVodeGetNumJacEvals(mem_, &v) == CV_SUCCESS) s.jac_evals += v;
  if (CVodeGetNumNonlinSolvIters(mem_, &v) == CV_SUCCESS) s.nonlin_iters += v;
  if (CVodeGetNumNonlinSolvConvFails(mem_, &v) == CV_SUCCESS) s.nonlin_conv_fails += v;
  if (CVodeGetNumErrTestFails(mem_, &v) == CV_SUCCESS) s.err_test_fails += v;
  if (roots_ && CVodeGetNumGEvals(mem_, &v) == CV_SUCCESS) s.root_evals += v;
}

SolverStats CvodeStage::stats() const {
  SolverStats s = done_;
  collect(s);
  return s;
}

void CvodeStage::reinit() {
  collect(done_);  // CVodeReInit resets the counters
  check(CVodeReInit(mem_, t_, y_), "CVodeReInit");
  check(CVodeSetStopTime(mem_, t_end_), "CVodeSetStopTime");
  init_roots();
}

bool CvodeStage::advance_to(double tout, std::vector<Switch>& switches) {
  const double close = 1e-13 * std::max(1.0, std::abs(tout));
  while (tout - t_ > close) {
    data_.rhs_message.clear();
    const int flag = CVode(mem_, tout, y_, &t_, CV_NORMAL);
    if (flag == CV_SUCCESS || flag == CV_TSTOP_RETURN) return true;
    if (flag == CV_ROOT_RETURN) {
      int found[2] = {0, 0};
      check(CVodeGetRootInfo(mem_, found), "CVodeGetRootInfo");
      if (data_.strain_limit > 0.0 && found[n_roots() - 1] != 0) {
        limit_hit_ = true;
        message_ = "the strain reached max_strain = " + std::to_string(data_.strain_limit) +
                   " (largest principal logarithmic strain) before the stress target: the "
                   "stress-controlled target is probably beyond failure (ill-posed stress "
                   "control; use strain control to reach failure)";
        return false;
      }
      Switch s;
      s.t = t_;
      s.to = data_.mode == Branch::plastic ? Branch::elastic : Branch::plastic;
      data_.ode->evaluate(t_, y(), data_.mode, data_.ev);
      s.indicator = data_.ev.rates.loading_indicator;
      s.stress = data_.ev.state.stress;
      s.F = data_.ev.F;
      switches.push_back(s);
      data_.mode = s.to;
      ++done_.switches;
      if (done_.switches > options_.max_switches) {
        message_ = "more than " + std::to_string(options_.max_switches) +
                   " elastic/plastic switches in one stage (chattering loading indicator)";
        return false;
      }
      reinit();
      continue;
    }
    message_ = std::string("CVODE ") + flag_name(flag);
    if (!data_.rhs_message.empty()) message_ += "; model: " + data_.rhs_message;
    if (!data_.cvode_message.empty()) message_ += "; " + data_.cvode_message;
    return false;
  }
  return true;
}

}  // namespace geo::elementtest
