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
  for (size_t i = 0; i < t.size(); ++i) if (t[i] >= t0) ++n;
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
    std::printf("  λ = %.2f m (%.1f Hz), rail body %s: |P|/a = %.4g N/m, linear %.4g N/m (%+.2f %%), peak P %.0f N "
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

TEST(RailBody, P2ForceAtADippedJointFollowsJenkinsFormula) {
  // The wheelset (unsprung mass M_u = 750 kg per wheel, P0 = 7.36 kN) at V over a dipped joint:
  // the vertical profile of both rails falls at slope α over d = 3 m into the joint and rises
  // again (total angle change 2α at the joint). Jenkins et al. (1974) for the track mass M_t,
  // stiffness K_t and damping C_t under the wheel (the rail body):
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
  const double alpha = 2e-4, d = 12.0, s_joint = 30.0;
  for (const double V : {20.0, 30.0}) {
    CoupledModel m = test::FreeWheelsetModel(test::ConeSetup(), 1500.0, V, (s_joint + 4.0 - 10.0) / V);
    m.run.initial_lateral_offset = 0.0;
    m.run.track_time_step = 2e-5;
    m.run.output_every = 1;
    m.contact_parameters.normal.law = contact::NormalDampingLaw::kNone;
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
    m.irregularities = track::IrregularityField::Build(spec, 0.0, 60.0, &diag);
    ASSERT_FALSE(diag.has_errors());
    LoadRecorder rec;
    const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rec);
    ASSERT_TRUE(out.completed) << out.failure;
    const double q0 = rec.q.front();
    const double t_joint = (s_joint - m.run.start_s) / V;
    const RailBodySpec& rb = m.run.rail_body;
    ASSERT_EQ(rec.rail_z.size(), rec.t.size());
    double p2 = 0.0;
    for (size_t i = 0; i < rec.t.size(); ++i)
      if (rec.t[i] > t_joint && rec.t[i] < t_joint + 20e-3)
        p2 = std::max(p2, -(rb.vertical_stiffness * rec.rail_z[i] + rb.vertical_damping * rec.rail_z_dot[i]));
    const double mu = 750.0;
    const double jenkins = q0 + 2.0 * alpha * V * std::sqrt(mu / (mu + rb.mass)) *
                                    (1.0 - rb.vertical_damping * kPi / (4.0 * std::sqrt(rb.vertical_stiffness * (mu + rb.mass)))) *
                                    std::sqrt(rb.vertical_stiffness * mu);
    std::printf("  V = %.0f m/s, 2α = %.1e rad: P2 − P0 = %.0f N, Jenkins %.0f N (%+.1f %%)\n", V, 2.0 * alpha, p2 - q0,
                jenkins - q0, 100.0 * ((p2 - q0) / (jenkins - q0) - 1.0));
    EXPECT_NEAR((p2 - q0) / (jenkins - q0), 1.0, 0.15 * ferro::test::TolScale()) << "V = " << V;
  }
}

}  // namespace
}  // namespace ferro::cosim
