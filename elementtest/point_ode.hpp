#pragma once
/// The material-point ODE integrated by CVODE (docs/elementtest.md §1, §3.3-3.4).
///
/// Unknowns y = [stress (6 plain components xx yy zz xy yz zx), the model's internal
/// variables, F (9, row-major) for mixed-control stages only]. On prescribed stages F is the
/// closed form exp(L (t - t0)) F0 and is not integrated.
///
/// Right-hand side at (t, y) in a given mode (Branch::elastic or Branch::plastic; never a
/// tolerance switch inside the RHS, docs/elementtest.md §3.3):
///  1. L from the path: prescribed, or D solved from the tangent (mixed control, a Newton loop
///     that ends after one correction for rate-linear models);
///  2. model.rate(state, D = sym L, mode) gives objective rates;
///  3. models::material_rates converts them to material rates with the chosen objective rate;
///  4. F' = L F.
#include <string>

#include "elementtest/loading_path.hpp"
#include "elementtest/stage_control.hpp"
#include "models/model.hpp"
#include "models/objective_rate.hpp"

namespace geo::elementtest {

/// Everything one evaluation of the right-hand side produces.
struct Evaluation {
  models::State state;
  Mat3 F = Mat3::Identity();
  Mat3 L = Mat3::Zero();
  models::RateResult rates;  ///< MATERIAL rates (stress and tensor internals converted)
  models::Status status = models::Status::ok;
  std::string message;
};

class PointOde {
 public:
  PointOde(const models::Model& model, models::RateKind kind);

  /// Sets up a stage: path, direction (+1/-1), pseudo-time and F at its start.
  void begin_stage(PathKind path, double sign, double t0, const Mat3& F0);
  /// Same with a control key of elementtest/stage_control.hpp (strain or stress).
  void begin_stage(PathKind path, const std::string& key, double sign, double t0, const Mat3& F0);
  /// A `general` stage with resolved component rates.
  void begin_general(const GeneralRates& rates, double t0, const Mat3& F0);

  int size() const { return 6 + n_internal_ + (integrate_F_ ? 9 : 0); }
  int internal_count() const { return n_internal_; }
  bool integrates_F() const { return integrate_F_; }
  PathKind path() const { return path_; }

  void pack(const models::State& state, const Mat3& F, double* y) const;
  void unpack(double t, const double* y, models::State& state, Mat3& F) const;

  /// Evaluates the right-hand side in `mode`. With `material_rates` false the objective rates
  /// are left unconverted (enough for the loading indicator; saves the spin computation).
  void evaluate(double t, const double* y, models::Branch mode, Evaluation& ev,
                bool material_rates = true) const;
  /// Writes the rates of `ev` (status ok) into ydot.
  void rates_to_vector(const Evaluation& ev, double* ydot) const;

  const models::Model& model() const { return model_; }
  models::RateKind rate_kind() const { return kind_; }

 private:
  void solve_mixed(Evaluation& ev, models::Branch mode) const;

  const models::Model& model_;
  models::RateKind kind_;
  int n_internal_;
  PathKind path_ = PathKind::simple_shear;
  double sign_ = 1.0;
  double t0_ = 0.0;
  Mat3 F0_ = Mat3::Identity();
  Mat3 L_ = Mat3::Zero();  ///< prescribed stages
  bool integrate_F_ = false;
  MixedControl mixed_;
};

}  // namespace geo::elementtest
