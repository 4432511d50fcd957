#pragma once
/// @file Time integration of the linear FE track, M ü + D u̇ + K u = f(t, u, u̇), with the
/// Newmark family and the predictor–corrector iterations of the paper (§5, eqs. 3–7):
/// <pre>
///   predictor (4)   ũ = u_n + Δt u̇_n + Δt²/2 (1 − 2β) ü_n
///             (5)   ũ̇ = u̇_n + Δt (1 − γ) ü_n
///   solve     (3)   K_eff ü_{n+1} = (1−α_f) f_{n+1} + α_f f_n − α_m M ü_n
///                                   − D[(1−α_f) ũ̇ + α_f u̇_n] − K[(1−α_f) ũ + α_f u_n]
///                   K_eff = (1−α_m) M + (1−α_f)(γΔt D + βΔt² K)
///   corrector (6)   u_{n+1} = ũ + βΔt² ü_{n+1}
///             (7)   u̇_{n+1} = ũ̇ + γΔt ü_{n+1}
/// </pre>
/// α_m = α_f = 0 is the paper's Newmark (eq. 3 with C → D); α_m = 0, α_f = −α is HHT-α
/// [Hilber, Hughes & Taylor, EESD 5, 1977]; both non-zero is generalised-α [Chung & Hulbert,
/// J. Appl. Mech. 60, 1993]. The external force f_{n+1} (contact forces) may depend on the trial
/// state: it is evaluated at the current estimate (ũ, ũ̇ first), eq. 3 is solved, and the
/// estimate is corrected until max|u^(k+1) − u^(k)| < ε_d and max|u̇^(k+1) − u̇^(k)| < ε_v. If
/// f^(k+1) is bit-identical to f^(k) the solve would repeat exactly: the step has converged and
/// the solve is skipped (a moving load costs one solve per step).
///
/// Invariants: K_eff is factorised once per time step size (SetTimeStep); Step() allocates
/// nothing (all scratch sized at Initialize); M, D, K share one sparsity pattern.
/// Average acceleration (β = 1/4, γ = 1/2) is unconditionally stable and conserves the energy of
/// an undamped linear system; γ > 1/2 damps numerically.
///
/// Failure modes: non-convergence of the iterations and non-finite values throw
/// NumericalError naming t, the step, the worst DOF and what to try.

#include <functional>
#include <string>

#include <Eigen/SparseCholesky>

#include "common/eigen_types.h"
#include "track/moving_loads.h"
#include "track/track_model.h"
#include "track/track_spec.h"

namespace ferro::track {

/// The effective α_m, α_f, β, γ of a scheme.
struct SchemeCoefficients {
  double alpha_m{0.0};
  double alpha_f{0.0};
  double beta{0.25};
  double gamma{0.5};
};

/// Resolves the scheme's coefficients.
/// @throws ferro::Error if β ≤ 0, γ < 1/2 (newmark), α ∉ [−1/3, 0] (hht), ρ∞ ∉ [0, 1].
SchemeCoefficients CalcSchemeCoefficients(const IntegratorSpec& spec);

/// The state of the track at t_n.
struct DynamicState {
  double t{0.0};
  long step{0};
  VecX u{};       ///< (n_dof) displacements, m and rad.
  VecX u_dot{};   ///< (n_dof) velocities.
  VecX u_ddot{};  ///< (n_dof) accelerations.
  VecX f{};       ///< (n_dof) total force f_n used at t_n (constant + external), N.
};

/// Report of one step.
struct StepReport {
  int iterations{0};     ///< Predictor–corrector iterations (≥ 2 unless max_iterations = 1).
  int solves{0};         ///< Solves of eq. 3 (≤ iterations).
  double change_u{0.0};  ///< Last max|Δu| between iterations, m.
  double change_u_dot{0.0};
};

/// The external force callback: given the trial time t_{n+1} and trial state (u, u̇), add the
/// external forces (dim n_dof, N) to *f, which arrives zeroed. Must not allocate if the step loop
/// is to stay allocation-free.
using ExternalForceFn = std::function<void(double t, const VecX& u, const VecX& u_dot, VecX* f)>;

/// The integrator (Model: the matrices and coefficients; State: DynamicState; Workspace: the
/// scratch vectors and the factorisation, all owned here).
class NewmarkIntegrator {
 public:
  /// Sizes everything and factorises K_eff. M, D, K: square, same size and same sparsity
  /// pattern (full storage, symmetric values); `constant_force` (dim n) is added to f at every
  /// evaluation (gravity). The state starts at rest at u = 0, t = 0.
  /// @throws ferro::Error if the sizes or patterns differ, the coefficients are invalid, or
  ///         K_eff is not positive definite.
  void Initialize(const SparseMat& M, const SparseMat& D, const SparseMat& K, const VecX& constant_force,
                  const IntegratorSpec& spec);

  /// Changes Δt > 0 and refactorises K_eff (not in the step loop: it allocates).
  void SetTimeStep(double dt);

  /// Sets the state at t; u̇_n, ü_n as given; f_n = constant + f_ext (used by α_f ≠ 0).
  /// @throws ferro::Error on a size mismatch.
  void SetState(double t, const VecX& u, const VecX& u_dot, const VecX& u_ddot, const VecX& f_ext);

  /// Puts back a state saved from state() (a checkpoint): the next Step repeats the one the
  /// saved integrator would have made, bit for bit. @throws ferro::Error on a size mismatch.
  void RestoreState(const DynamicState& state);

  /// Sets the static equilibrium under the constant force plus f_ext(t, 0, 0): K u = f, u̇ = 0,
  /// ü = 0 (no start-up transient). With `loads_in_equilibrium` false only the constant force is
  /// balanced and ü = M⁻¹(f − K u) is computed with f including f_ext.
  /// @throws NumericalError if K is singular (a mechanism).
  void SetStaticState(double t, const ExternalForceFn& f_ext, bool loads_in_equilibrium);

  /// Advances one step of Δt. @throws NumericalError if the iterations do not converge in
  /// max_iterations or a value becomes non-finite (the state is then left at t_n).
  StepReport Step(const ExternalForceFn& f_ext);

  const DynamicState& state() const { return state_; }
  const SchemeCoefficients& coefficients() const { return coef_; }
  double time_step() const { return dt_; }
  int num_dofs() const { return n_; }
  /// The effective matrix's values after the last SetTimeStep (same pattern as K).
  const SparseMat& K_eff() const { return K_eff_; }

  /// y = D x_v + K x_u + c_m M x_a, one pass over the common pattern (no allocation).
  void CalcCombinedProduct(const VecX& x_u, const VecX& x_v, const VecX& x_a, double c_m, VecX* y) const;

 private:
  void SolveEffective(const VecX& b, VecX* x);

  int n_{0};
  IntegratorSpec spec_{};
  SchemeCoefficients coef_{};
  double dt_{0.0};
  SparseMat M_{}, D_{}, K_{}, K_eff_{};
  VecX f_const_{};
  Eigen::SimplicialLDLT<SparseMat, Eigen::Lower> ldlt_{};
  VecX inv_d_{};  // (n) 1 / D of the LDLᵀ factorisation
  DynamicState state_{};
  // Workspace (dim n each).
  VecX u_tilde_, v_tilde_, x_u_, x_v_, r0_, rhs_, a_new_, u_est_, v_est_, f_ext_, f_prev_, tmp_;
};

/// The dynamic flexible track: a TrackModel's M, D, K, gravity and moving loads integrated by a
/// NewmarkIntegrator. The co-simulation drives it with Step(contact), where `contact` adds the
/// wheel–rail forces for a trial track state; the spec's moving loads are added as well.
class TrackDynamics {
 public:
  /// Sizes everything, factorises K_eff and sets the initial static state (spec.initial_state).
  /// @throws ferro::InputError if a moving load starts off the track; NumericalError if K or K_eff
  ///         is singular.
  TrackDynamics(const TrackModel& model, const DynamicAnalysisSpec& spec);
  TrackDynamics(const TrackDynamics&) = delete;
  TrackDynamics& operator=(const TrackDynamics&) = delete;

  /// One step; `contact` (may be empty) adds the contact forces at the trial state.
  StepReport Step(const ExternalForceFn& contact = nullptr);

  const DynamicState& state() const { return integrator_.state(); }
  const NewmarkIntegrator& integrator() const { return integrator_; }
  const MovingLoadSet& moving_loads() const { return loads_; }
  const TrackModel& model() const { return *model_; }
  const DynamicAnalysisSpec& spec() const { return spec_; }
  /// Number of steps for spec().duration.
  long num_steps() const;

 private:
  const TrackModel* model_;
  DynamicAnalysisSpec spec_;
  MovingLoadSet loads_;
  NewmarkIntegrator integrator_{};
  const ExternalForceFn* contact_{nullptr};
  ExternalForceFn all_forces_{};
};

/// "node 12 (uz)" name of a DOF (as fem::DofName).
std::string DynamicDofName(int dof);

}  // namespace ferro::track
