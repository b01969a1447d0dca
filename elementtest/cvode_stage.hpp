#pragma once
/// One loading stage integrated by SUNDIALS CVODE 6.4 (BDF, dense direct linear solver,
/// difference-quotient Jacobian, vector absolute tolerances), with elastic/plastic switches
/// located by a root function on the model's loading indicator (docs/elementtest.md §3.3):
///  - plastic mode: root when the indicator FALLS through 0 -> switch to elastic;
///  - elastic mode: root when the indicator RISES through 0 -> switch to plastic;
///  - at a root: flip the mode flag, CVodeReInit at the root, CVodeRootInit again.
/// Models without a plastic branch get no root function.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <string>
#include <vector>

#include "elementtest/case_file.hpp"
#include "elementtest/point_ode.hpp"

namespace geo::elementtest {

struct SolverStats {
  long steps = 0, rhs_evals = 0, rhs_evals_jacobian = 0, jac_evals = 0, nonlin_iters = 0,
       nonlin_conv_fails = 0, err_test_fails = 0, root_evals = 0;
  int switches = 0;
  void add(const SolverStats& o);
};

/// Owns a SUNContext (one per run).
class SundialsContext {
 public:
  SundialsContext();
  ~SundialsContext();
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

/// A located elastic/plastic switch.
struct Switch {
  double t = 0.0;
  double indicator = 0.0;  ///< loading indicator at the root (old mode)
  models::Branch to = models::Branch::elastic;
  Mat3 stress = Mat3::Zero();
  Mat3 F = Mat3::Identity();
};

class CvodeStage {
 public:
  /// y0 and atol have ode.size() entries; `roots` enables the loading-indicator root.
  /// `strain_limit` > 0 adds a root on the largest principal logarithmic strain |ln stretch|
  /// reaching it (stress-controlled stages: a target beyond failure ends there, never hangs).
  CvodeStage(SundialsContext& ctx, const PointOde& ode, const IntegratorOptions& options,
             const std::vector<double>& atol, double t0, const std::vector<double>& y0,
             double t_end, models::Branch mode, bool roots, double strain_limit = 0.0);
  ~CvodeStage();
  CvodeStage(const CvodeStage&) = delete;
  CvodeStage& operator=(const CvodeStage&) = delete;

  /// Integrates to tout (<= t_end), flipping the mode at every root. Returns false on failure
  /// (message() says why; t() and y() are then the last successful step).
  bool advance_to(double tout, std::vector<Switch>& switches);

  double t() const { return t_; }
  const double* y() const;
  models::Branch mode() const { return data_.mode; }
  const std::string& message() const { return message_; }
  /// True when advance_to stopped at the strain limit.
  bool strain_limit_reached() const { return limit_hit_; }
  /// Statistics so far (including segments before each reinitialisation).
  SolverStats stats() const;

  /// Data handed to the CVODE callbacks.
  struct CallbackData {
    const PointOde* ode = nullptr;
    models::Branch mode = models::Branch::elastic;
    Evaluation ev;                ///< work space
    std::string rhs_message;      ///< last failing RHS evaluation
    std::string cvode_message;    ///< last CVODE error message
    bool fatal = false;           ///< the model reported an unrecoverable failure
    bool indicator_root = false;  ///< root 0 is the loading indicator
    double strain_limit = 0.0;    ///< > 0: last root is strain_limit - max |ln stretch|
  };

 private:
  void check(int flag, const char* what);
  void collect(SolverStats& into) const;
  void reinit();
  void init_roots();
  int n_roots() const;

  const PointOde& ode_;
  const IntegratorOptions& options_;
  double t_, t_end_;
  bool roots_;
  N_Vector y_ = nullptr, atol_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  CallbackData data_;
  SolverStats done_;  ///< statistics of segments finished by a reinitialisation
  std::string message_;
  bool limit_hit_ = false;
};

/// Largest principal logarithmic strain max_i |ln lambda_i| of F (lambda_i its stretches).
double max_log_strain(const Mat3& F);

}  // namespace geo::elementtest
