#pragma once
/// @file Time integration of the multibody equations with SUNDIALS CVODE (variable step and
/// order, predictor–corrector): Adams–Moulton (orders 1–12, fixed-point corrector) for
/// non-stiff models, BDF (orders 1–5, Newton corrector with a dense difference-quotient
/// Jacobian) for stiff ones [Hindmarsh et al., ACM TOMS 31 (2005) 363–396]. Output comes at
/// fixed communication times t_k = t0 + k Δt; external loads (contact forces) may be changed
/// at those times (SetExternalForce, or the callback given to Run), and are held constant in
/// between. Static equilibrium is found by Newton steps on h(q) − D(q)ᵀλ = 0, Φ(q) = 0.
///
/// Integrated vector y = [q (7n), v (6n), E_d, W_a] with E_d the energy dissipated by the
/// dampers and W_a the work of the actuators, the driving constraints (−λᵀ D v) and the
/// external loads, so that
/// T + V + E_d − W_a stays constant (the energy balance).
///
/// CVODE's headers stay in mbs_simulator.cpp (the module links SUNDIALS privately).

#include <functional>
#include <memory>
#include <string>

#include "multibody/mbs_system.h"

namespace ferro::multibody {

/// The most output samples a run may write (t_end / output_step): each is a CSV row per body,
/// element and joint, so more is neither readable nor storable.
inline constexpr double kMaxOutputSamples = 1e7;

/// Integrator settings (the `simulation:` block of the model file).
struct SimulationConfig {
  enum class Method { kAdams, kBdf };
  Method method{Method::kAdams};      ///< "adams" (non-stiff) or "bdf" (stiff).
  double t_end{1.0};                  ///< s, > 0.
  double output_step{0.01};           ///< communication interval Δt in s, > 0.
  double relative_tolerance{1e-6};    ///< > 0.
  double absolute_tolerance{1e-8};    ///< on positions (m), velocities (m/s), > 0.
  double max_step{0.0};               ///< s, ≥ 0; 0 = no limit.
  long max_steps_per_output{100000};  ///< internal steps allowed per Δt, ≥ 1.
  /// Never step past a communication time (CVODE stop time): needed when the applied forces
  /// change at the communication times (co-simulation), so that no internal step uses the
  /// forces of the previous interval beyond its end.
  bool stop_at_outputs{false};
};

/// Static equilibrium settings.
struct StaticConfig {
  double force_tolerance{1e-6};  ///< converged when |h − Dᵀλ|∞ ≤ this × (1 + max m|g|) (N, N m) and |Φ|∞ ≤ 1e-10.
  int max_iterations{100};  ///< ≥ 1.
};

/// Result of a static solve.
struct StaticResult {
  bool converged{false};
  int iterations{0};
  double residual{0.0};  ///< |h − Dᵀλ|∞ in N (or N m) at the end.
};

/// Solves for the rest configuration at state->t (velocities set to zero; drivers held at
/// their value at t): h(q) − D(q)ᵀλ = 0 and Φ(q) = 0 for the 6n position increments and the m
/// multipliers, by Newton steps (column-pivoting QR of the forward-difference Jacobian), with
/// Levenberg–Marquardt steps when a Newton step does not reduce the residual. Moves state->q.
/// Directions without stiffness (a free wheel spin) are left where they are. Check
/// StaticResult::converged: a mechanism held by nothing has no equilibrium.
StaticResult SolveStaticEquilibrium(const Model& model, const ExternalLoads* loads, const StaticConfig& config,
                                    State* state);

/// What Run reports at each communication time.
struct OutputSample {
  const State* state{nullptr};
  const Workspace* workspace{nullptr};  ///< accelerations, λ, element outputs at `state`.
  const std::vector<JointReaction>* reactions{nullptr};
  Energy energy{};
  double dissipated{0.0};     ///< E_d (J) since t0.
  double external_work{0.0};  ///< W_a (J) since t0: actuators, drivers, external loads.
  long steps{0};              ///< CVODE steps so far (over every restart).
  long rhs_evaluations{0};
  long output_index{0};  ///< k of t_k = t0 + k Δt (0 at the start).
};

/// Where a Run continues an earlier one that stopped at a communication time (a checkpoint,
/// docs/cosim.md §5): from the state there, with its output index and accumulators. The earlier
/// run must have restarted its integrator at that time (Simulator::RequestRestart) for the two to
/// agree bit for bit.
struct Continuation {
  double t0{0.0};             ///< the first run's start, s: t_k = t0 + k Δt.
  long output_index{0};       ///< k of the state given to Run.
  double dissipated{0.0};     ///< E_d there, J.
  double external_work{0.0};  ///< W_a there, J.
  long steps{0};
  long rhs_evaluations{0};
};

/// Integrates a Model with CVODE.
class Simulator {
 public:
  /// `model` must outlive the Simulator. @throws Error if the config is invalid.
  Simulator(const Model& model, const SimulationConfig& config);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Sets the external load on `body` (at its cm, W) from now on.
  void SetExternalForce(BodyIndex body, const Vec3& f_W, const Vec3& t_W);
  const ExternalLoads& external_loads() const { return loads_; }

  /// Forces that depend on the state (e.g. the wheel–rail contact), evaluated at every
  /// right-hand side: the function adds its forces (W, at the body cm) to `loads`, which holds
  /// the external loads on entry. It must not allocate; it may throw ferro::NumericalError to
  /// stop the run.
  using AppliedForceFn = std::function<void(const State& state, ExternalLoads* loads)>;
  void SetAppliedForce(AppliedForceFn fn) { applied_ = std::move(fn); }

  /// Auxiliary first-order states integrated with the bodies: y = [q, v, E_d, W_a, aux]. `fn`
  /// writes their derivatives at a state (whose `aux` holds them); it is called right after the
  /// applied forces at the same state, so it may use what AppliedForceFn computed there (e.g.
  /// the contact forces on the rail masses under the wheels). It must not allocate. The initial
  /// state given to Run must then hold `size` values in `aux`.
  using AuxiliaryRhsFn = std::function<void(const State& state, double* aux_dot)>;
  void SetAuxiliaryStates(int size, double absolute_tolerance, AuxiliaryRhsFn fn);

  /// The external plus applied loads of the last evaluation (RHS or output).
  const ExternalLoads& total_loads() const { return total_loads_; }

  /// Called at each communication time (t0 included) before the next interval: may change
  /// the external loads (e.g. from contact), may return false to stop the run.
  using OutputCallback = std::function<bool(const OutputSample&)>;

  /// Integrates from `initial` (assumed consistent: see AssembleConfiguration) to t_end.
  /// @throws NumericalError with the time, the CVODE flag and a hint if the integration fails
  /// or a non-finite value appears.
  void Run(const State& initial, const OutputCallback& on_output);
  /// Continues an earlier run from `state` at output `from.output_index` (state.t =
  /// from.t0 + k Δt): the first output callback is at k + 1 (the earlier run reported k).
  void Continue(const State& state, const Continuation& from, const OutputCallback& on_output);

  /// From an output callback: restart the integrator's multistep history at this communication
  /// time (CVodeReInit), as a continuation from here must (a checkpoint).
  void RequestRestart() { restart_requested_ = true; }

  /// One right-hand-side evaluation y → ẏ, as CVODE calls it (for benchmarks and tests);
  /// y and ydot have size 13 n + 2. Allocation-free.
  void EvalRhs(double t, const double* y, double* ydot);

  /// The loads at `state` (external + applied) into total_loads().
  const ExternalLoads& CalcTotalLoads(const State& state);

  long rhs_evaluations() const { return rhs_evaluations_; }
  int state_size() const { return model_.num_positions() + model_.num_velocities() + 2 + num_aux_; }

 private:
  const Model& model_;
  SimulationConfig config_;
  ExternalLoads loads_{};
  int num_aux_{0};
  double aux_atol_{0.0};
  AuxiliaryRhsFn aux_rhs_{};
  ExternalLoads total_loads_{};   // loads_ + applied_, per evaluation
  ExternalLoads loads_before_{};  // loads_ before an output callback (change detection)
  AppliedForceFn applied_{};
  State state_{};
  Workspace ws_{};
  long rhs_evaluations_{0};
  bool restart_requested_{false};

  void Integrate(const State& initial, const Continuation* from, const OutputCallback& on_output);
};

}  // namespace ferro::multibody
