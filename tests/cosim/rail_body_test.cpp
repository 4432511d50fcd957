// The rail body of a rigid track (cosim/run_spec.h RailBodySpec): a wheelset rolling over a
// sinusoidal vertical irregularity against the linear frequency-response solution of the
// unsprung mass on the linearised Hertz spring on the rail mass, spring and damper; the static
// seating on the rail bodies.

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "cosim_test_models.h"
#include "track/irregularities.h"

namespace ferro::cosim {
namespace {

constexpr double kPi = 3.14159265358979323846;

class LoadRecorder final : public RunObserver {
 public:
  std::vector<double> t, q, penetration, z;
  std::vector<double> rail_z, rail_z_dot;  // wheel 0's rail body (empty without rail bodies)
  bool OnFrame(const RunFrame& f) override {
    t.push_back(f.t);
    const VecX& aux = f.vehicle->state->aux;
    if (aux.size() >= 4) {
      rail_z.push_back(aux[1]);
      rail_z_dot.push_back(aux[3]);
    }
    q.push_back((*f.wheels)[0].Q);
    penetration.push_back((*f.wheels)[0].penetration);
    z.push_back((*f.wheelsets)[0].z);
    return true;
  }
};

/* Amplitude of the component of x at frequency f (least squares on cos, sin and a constant)
   over the samples with t ≥ t0. */
double HarmonicAmplitude(const std::vector<double>& t, const std::vector<double>& x, double f, double t0) {
  Eigen::MatrixXd A(0, 3);
  std::vector<double> rows;
  int n = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) ++n;
  A.resize(n, 3);
  Eigen::VectorXd b(n);
  int r = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0) continue;
    A(r, 0) = std::cos(2.0 * kPi * f * t[i]);
    A(r, 1) = std::sin(2.0 * kPi * f * t[i]);
    A(r, 2) = 1.0;
    b[r++] = x[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  return std::hypot(c[0], c[1]);
}

/* |P/a| of the linear model: wheel mass m_w on the Hertz spring k_H on the rail mass m_r held by
   k_r, c_r (per wheel; irregularity a under the contact, P the dynamic wheel load):
     m_w Z̈_w = P,  m_r Z̈_r = −P − k_r Z_r − c_r Ż_r,  P = k_H (Z_r + a − Z_w).
   Without a rail body (rigid rails) Z_r = 0. */
double LinearLoadPerAmplitude(double m_w, double k_H, const RailBodySpec& rb, double f) {
  const double w = 2.0 * kPi * f;
  using C = std::complex<double>;
  if (!rb.enabled) return std::abs(k_H * m_w * w * w / (k_H - m_w * w * w));
  // Unknowns Z_w, Z_r for a = 1.
  const C a11 = -m_w * w * w + k_H, a12 = -k_H;
  const C a21 = -k_H, a22 = -rb.mass * w * w + k_H + rb.vertical_stiffness + C(0.0, w * rb.vertical_damping);
  const C b1 = k_H, b2 = -k_H;
  const C det = a11 * a22 - a12 * a21;
  const C zw = (b1 * a22 - a12 * b2) / det, zr = (a11 * b2 - a21 * b1) / det;
  return std::abs(k_H * (zr + 1.0 - zw));
}

struct Case {
  double wavelength;  // m
  bool rail_body;
};

TEST(RailBody, VerticalWheelLoadOverASinusoidFollowsTheLinearFrequencyResponse) {
  // A 1500 kg wheelset with conical wheels on crowned rails (one Hertz contact per wheel, no
  // suspension), rolling at 20 m/s over z = a sin(2π s/λ), a = 1 µm (the dynamic load stays
  // within 11 % of the 7.4 kN static load). The linear Hertz stiffness k_H = 1.5 Q0/δ0 from the
  // run's own static state. The first 0.35 s are omitted (the P2 mode, ζ ≈ 0.07 at 62 Hz, has
  // decayed by e⁻⁹ by then). Measured: within 0.31 % at 10–154 Hz, through the P2 resonance, with
  // and without the rail body. Tolerance 1 %: the Hertz nonlinearity (second order in
  // P/Q0 ≤ 0.11: ~0.5 %) and the integrator tolerances.
  const double V = 20.0, amplitude = 1e-6;
  const std::vector<Case> cases = {{2.0, true}, {0.4, true}, {0.32, true}, {0.13, true}, {0.4, false}, {0.13, false}};
  for (const Case& c : cases) {
    CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, V, 0.9);
    m.run.initial_lateral_offset = 0.0;
    m.run.track_time_step = 5e-5;
    m.run.output_every = 1;
    m.run.rail_body.enabled = c.rail_body;
    m.contact_parameters.normal.law = contact::NormalDampingLaw::kNone;
    m.irregularities = test::SineVerticalProfile(amplitude, c.wavelength, 60.0);
    LoadRecorder rec;
    const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rec);
    ASSERT_TRUE(out.completed) << out.failure;
    const double q0 = rec.q.front(), delta0 = rec.penetration.front();
    const double k_H = 1.5 * q0 / delta0;
    const double f = V / c.wavelength;
    const double measured = HarmonicAmplitude(rec.t, rec.q, f, 0.35) / amplitude;
    const double linear = LinearLoadPerAmplitude(750.0, k_H, m.run.rail_body, f);
    std::printf(
        "  λ = %.2f m (%.1f Hz), rail body %s: |P|/a = %.4g N/m, linear %.4g N/m (%+.2f %%), peak P %.0f N "
        "of Q0 %.0f N\n",
        c.wavelength, f, c.rail_body ? "on " : "off", measured, linear, 100.0 * (measured / linear - 1.0),
        measured * amplitude, q0);
    EXPECT_NEAR(measured / linear, 1.0, 0.01 * ferro::test::TolScale()) << "λ = " << c.wavelength;
  }
}

TEST(RailBody, TheWheelsetIsSeatedOnTheRailBodiesStaticDeflection) {
  // At t = 0 the rail body carries the static wheel load Q0 on its spring (z_r = −Q0/k_z), and
  // the wheelset sits on it with the Hertz penetration of Q0: a run without irregularities then
  // stays at Q0 (no drop onto the rail bodies: unseated, the wheelset falls 49 µm and the load
  // swings by ±100 %). Measured 2.3 N (3e-4 Q0) from the spin creep's vertical part and the
  // hysteresis term as the contact settles; tolerance 1e-3 Q0.
  const auto model_with = [](bool rail_body) {
    CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, 20.0, 0.2);
    m.run.rail_body.enabled = rail_body;
    return m;
  };
  const CoupledModel m = model_with(true), m_without = model_with(false);
  RunParameters centred = DefaultRunParameters(m.run);
  centred.initial_lateral_offset = 0.0;
  LoadRecorder with, without;
  ASSERT_TRUE(RunInProcess(m, centred, TrackFlexibility::kRigid, &with).completed);
  ASSERT_TRUE(RunInProcess(m_without, centred, TrackFlexibility::kRigid, &without).completed);
  const double q0 = with.q.front();
  double worst = 0.0;
  for (double q : with.q) worst = std::max(worst, std::abs(q - q0));
  constexpr double kSeatedLoadRelTol = 1e-3;  // of Q0: the settling measured above is 3e-4 Q0
  EXPECT_LT(worst, kSeatedLoadRelTol * q0 * ferro::test::TolScale());
  // Both runs start from the static equilibrium of the same wheelset on the same contact: their
  // initial loads differ only by the equilibrium solutions' residuals.
  constexpr double kStaticLoadRelTol = 1e-6;
  EXPECT_NEAR(q0, without.q.front(), kStaticLoadRelTol * q0 * ferro::test::TolScale());
  // The wheelset is lower by the rail body's static deflection Q0/k_z (49 µm): both sit on the
  // Hertz penetration of the same Q0 (to 1e-6, above), so the heights differ by that deflection up
  // to the same residuals; 1e-3 of it leaves them ample room.
  constexpr double kSagRelTol = 1e-3;
  const double sag = without.z.front() - with.z.front();
  const double sag_expected = q0 / m.run.rail_body.vertical_stiffness;
  EXPECT_NEAR(sag, sag_expected, kSagRelTol * sag_expected * ferro::test::TolScale());
}

/* The wheelset of the tests above (1500 kg, conical wheels, no normal damping) at V over a
   dipped joint at s = 30 m: the vertical profile of both rails falls at slope α over d = 12 m into
   the joint and rises again (a slope change of 2α at the joint, sampled every 5 mm), rigid track
   with rail bodies, outputs every 20 µs. Returns the model run and the joint's time. */
double RunOverADippedJoint(double V, double alpha, CoupledModel* m, LoadRecorder* rec) {
  const double d = 12.0, s_joint = 30.0;
  *m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, V, (s_joint + 4.0 - 10.0) / V);
  m->run.initial_lateral_offset = 0.0;
  m->run.track_time_step = 2e-5;
  m->run.output_every = 1;
  m->contact_parameters.normal.law = contact::NormalDampingLaw::kNone;
  track::IrregularitySetSpec spec;
  spec.present = true;
  track::MeasuredIrregularitySpec r;
  r.component = track::IrregularityComponent::kVerticalProfile;
  for (int k = 0; k <= 12000; ++k) {
    const double s = 0.005 * k;
    r.s.push_back(s);
    r.value.push_back(std::abs(s - s_joint) < d ? -alpha * (d - std::abs(s - s_joint)) : 0.0);
  }
  spec.measured.push_back(r);
  Diagnostics diag;
  m->irregularities = track::IrregularityField::Build(spec, 0.0, 60.0, &diag);
  EXPECT_FALSE(diag.has_errors());
  const RunOutcome out = RunInProcess(*m, DefaultRunParameters(m->run), TrackFlexibility::kRigid, rec);
  EXPECT_TRUE(out.completed) << out.failure;
  EXPECT_EQ(rec->rail_z.size(), rec->t.size());
  return (s_joint - m->run.start_s) / V;
}

TEST(RailBody, P2ForceAtADippedJointFollowsJenkinsFormula) {
  // The wheelset (unsprung mass M_u = 750 kg per wheel, P0 = 7.36 kN) at V over a dipped joint
  // (RunOverADippedJoint). Jenkins et al. (1974) for the track mass M_t, stiffness K_t and damping
  // C_t under the wheel (the rail body):
  //   P2 = P0 + 2α V √(M_u/(M_u + M_t)) [1 − C_t π / (4 √(K_t (M_u + M_t)))] √(K_t M_u).
  // Jenkins' P2 is the force of the P2 mode on the track (the rail mass and wheel moving
  // together on K_t, C_t after the joint's velocity step 2αV has been shared by momentum): here
  // the rail body's spring–damper force K_t z + C_t ż, its largest value in the 20 ms after the
  // joint (the dip is 12 m long so that the entry kink's P2 response has decayed, e⁻¹⁰, by the
  // joint). Measured +10.0 % at 20 m/s and +9.6 % at 30 m/s, the same at 2α = 1e-4 (+10.3/+10.1 %:
  // linear). The formula is the rigid-contact oscillator's peak to first order in damping: solved
  // exactly, that oscillator's force peak is 2.2 % above it; the rest is the Hertz spring in
  // series (the wheel hands its momentum to the rail mass through the P1 mode over ~1 ms, not at
  // once). Tolerance 15 %: the formula's own idealisation, not our numerics (checked to 0.3 % by
  // the frequency response above).
  const double alpha = 2e-4;
  for (const double V : {20.0, 30.0}) {
    CoupledModel m;
    LoadRecorder rec;
    const double t_joint = RunOverADippedJoint(V, alpha, &m, &rec);
    if (HasFailure()) return;
    const double q0 = rec.q.front();
    const RailBodySpec& rb = m.run.rail_body;
    double p2 = 0.0;
    for (size_t i = 0; i < rec.t.size(); ++i)
      if (rec.t[i] > t_joint && rec.t[i] < t_joint + 20e-3)
        p2 = std::max(p2, -(rb.vertical_stiffness * rec.rail_z[i] + rb.vertical_damping * rec.rail_z_dot[i]));
    const double mu = 750.0;
    const double jenkins =
        q0 + 2.0 * alpha * V * std::sqrt(mu / (mu + rb.mass)) *
                 (1.0 - rb.vertical_damping * kPi / (4.0 * std::sqrt(rb.vertical_stiffness * (mu + rb.mass)))) *
                 std::sqrt(rb.vertical_stiffness * mu);
    std::printf("  V = %.0f m/s, 2α = %.1e rad: P2 − P0 = %.0f N, Jenkins %.0f N (%+.1f %%)\n", V, 2.0 * alpha, p2 - q0,
                jenkins - q0, 100.0 * ((p2 - q0) / (jenkins - q0) - 1.0));
    EXPECT_NEAR((p2 - q0) / (jenkins - q0), 1.0, 0.15 * ferro::test::TolScale()) << "V = " << V;
  }
}

/* The linear wheel – Hertz spring – rail body system after the joint, integrated by RK4 (1 µs):
   wheel w (mass M_u, up +), rail body z (mass m, spring k_t, damper c_t to the ground), contact
   force change ΔP = k_H (z + r − w) with the profile r rising at αV after the joint; at the joint
   the wheel runs down the slope in the steady state (w = r, ẇ = −αV, z = ż = 0). Returns the
   largest ΔP within `window` s. */
double LinearP1(double M_u, double k_H, double m, double k_t, double c_t, double alpha, double V, double window) {
  using State = Eigen::Vector4d;  // w, ẇ, z, ż; r(0) = 0 at the joint
  const auto rate = [&](double t, const State& x) {
    const double dP = k_H * (x[2] + alpha * V * t - x[0]);
    return State(x[1], dP / M_u, x[3], (-dP - k_t * x[2] - c_t * x[3]) / m);
  };
  State x(0.0, -alpha * V, 0.0, 0.0);
  const double h = 1e-6;
  double peak = 0.0;
  for (double t = 0.0; t < window; t += h) {
    const State k1 = rate(t, x), k2 = rate(t + h / 2, x + h / 2 * k1), k3 = rate(t + h / 2, x + h / 2 * k2),
                k4 = rate(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    peak = std::max(peak, k_H * (x[2] + alpha * V * (t + h) - x[0]));
  }
  return peak;
}

TEST(RailBody, P1ForceAtADippedJointFollowsJenkinsFormula) {
  // The P1 force: the high-frequency peak of the contact force right after the joint, as the
  // wheel's velocity step 2αV against the rail is taken up by the Hertz spring k_H between the
  // unsprung mass M_u and the track mass m_t (Jenkins et al. 1974):
  //   P1 = P0 + 2α V √(k_H m_t / (1 + m_t/M_u)),
  // the peak of the two masses on the spring alone (the track's spring and damper act too slowly
  // to matter within the P1 quarter period, 0.6 ms here). k_H = 3P0/(2δ0), linearised at the
  // static load; 2α = 1e-4 keeps P1 − P0 under 10 % of P0 (Hertz nearly linear).
  // The same three-element system with the rail body's spring and damper kept, integrated here
  // (LinearP1), is the tight check of our numerics; with k_t = c_t = 0 it must give Jenkins'
  // closed form (a check of LinearP1 itself).
  // Measured (2026-12-25): P1 − P0 +1.5 % (20 m/s) and +1.4 % (30 m/s) from the linear model
  // (the 5 mm sampling rounds the kink over 0.25 ms, the Hertz law is not quite linear:
  // tolerance 2 %); the linear model is 4.5 % above Jenkins' form, because the rail body's
  // k_t = 150 MN/m is not small beside this soft contact's k_H = 381 MN/m (the formula assumes
  // k_t ≪ k_H: on S1002/60E1 under 75 kN k_H ≈ 1.4 GN/m); measured against Jenkins +6.0 % and
  // +5.9 %: tolerance 8 % (the 4.5 % idealisation and the 2 % above).
  const double alpha = 5e-5;
  for (const double V : {20.0, 30.0}) {
    CoupledModel m;
    LoadRecorder rec;
    const double t_joint = RunOverADippedJoint(V, alpha, &m, &rec);
    if (HasFailure()) return;
    const double q0 = rec.q.front(), k_H = 1.5 * q0 / rec.penetration.front();
    const RailBodySpec& rb = m.run.rail_body;
    const double M_u = 750.0, window = 2e-3;
    double p1 = 0.0;
    for (size_t i = 0; i < rec.t.size(); ++i)
      if (rec.t[i] > t_joint && rec.t[i] < t_joint + window) p1 = std::max(p1, rec.q[i]);
    const double jenkins = 2.0 * alpha * V * std::sqrt(k_H * rb.mass / (1.0 + rb.mass / M_u));
    const double linear = LinearP1(M_u, k_H, rb.mass, rb.vertical_stiffness, rb.vertical_damping, alpha, V, window);
    std::printf(
        "  V = %.0f m/s, 2α = %.1e rad, k_H = %.3g N/m: P1 − P0 = %.1f N; Jenkins %.1f N (%+.2f %%); "
        "linear model %.1f N (%+.2f %%; without k_t, c_t %.1f N)\n",
        V, 2.0 * alpha, k_H, p1 - q0, jenkins, 100.0 * ((p1 - q0) / jenkins - 1.0), linear,
        100.0 * ((p1 - q0) / linear - 1.0), LinearP1(M_u, k_H, rb.mass, 0.0, 0.0, alpha, V, window));
    EXPECT_NEAR(LinearP1(M_u, k_H, rb.mass, 0.0, 0.0, alpha, V, window) / jenkins, 1.0, 1e-6);
    EXPECT_NEAR((p1 - q0) / linear, 1.0, 0.02 * ferro::test::TolScale()) << "V = " << V;
    EXPECT_NEAR((p1 - q0) / jenkins, 1.0, 0.08 * ferro::test::TolScale()) << "V = " << V;
  }
}

}  // namespace
}  // namespace ferro::cosim
