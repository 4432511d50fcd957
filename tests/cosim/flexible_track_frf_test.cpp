// The vertical dynamic wheel load of a wheelset rolling over a sinusoidal vertical irregularity on
// the flexible FE track, against the linear frequency-response solution computed here
// independently of the co-simulation: the unsprung mass on the linearised Hertz spring on the
// FE track's receptance, H_T(ω) = u_z/F at the wheel for equal harmonic loads on both rails
// (a direct complex solve of (K − ω²M + iωD) u = F with the track model's matrices, at points
// across one sleeper bay). Per wheel, with the irregularity r = a e^{iωt} under the contact,
//   P = r / (1/k_H + H_T(ω) − 1/(m_w ω²)),      m_w half the wheelset's mass.
// The co-simulation integrates the same track with Newmark's average acceleration at 1e-4 s
// and exchanges the contact forces every step; the wheel rolls across the sleepers, so the
// track under it changes between the bay's receptances (its load at the sleeper-passing
// frequency and harmonics is fitted separately).

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/SparseLU>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "cosim_test_models.h"
#include "track/irregularities.h"

namespace ferro::cosim {
namespace {

constexpr double kPi = 3.14159265358979323846;

class LoadRecorder final : public RunObserver {
 public:
  std::vector<double> t, q, penetration;
  bool OnFrame(const RunFrame& f) override {
    t.push_back(f.t);
    q.push_back((*f.wheels)[0].Q);
    penetration.push_back((*f.wheels)[0].penetration);
    return true;
  }
};

/* Amplitude of x at frequency f over t ≥ t0: least squares on cos and sin at f, a constant, and
   cos and sin at the sleeper-passing harmonics k f_s (k = 1 … 8) that the moving wheel also sees. */
double HarmonicAmplitude(const std::vector<double>& t, const std::vector<double>& x, double f, double f_s, double t0) {
  std::vector<size_t> rows;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) rows.push_back(i);
  constexpr int kHarmonics = 8;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 3 + 2 * kHarmonics);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  for (size_t r = 0; r < rows.size(); ++r) {
    const double ti = t[rows[r]];
    const auto R = static_cast<Eigen::Index>(r);
    A(R, 0) = std::cos(2.0 * kPi * f * ti);
    A(R, 1) = std::sin(2.0 * kPi * f * ti);
    A(R, 2) = 1.0;
    for (int k = 1; k <= kHarmonics; ++k) {
      A(R, 1 + 2 * k) = std::cos(2.0 * kPi * k * f_s * ti);
      A(R, 2 + 2 * k) = std::sin(2.0 * kPi * k * f_s * ti);
    }
    b[R] = x[rows[r]];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  return std::hypot(c[0], c[1]);
}

/* H_T(ω) at rail points s_j (left rail's vertical displacement, downward, per unit downward load
   on each rail at s_j). */
std::vector<std::complex<double>> TrackReceptance(const track::TrackModel& model, const std::vector<double>& s,
                                                  double f) {
  using Complex = std::complex<double>;
  using CSparse = Eigen::SparseMatrix<Complex>;
  const SparseMat& K = model.system().K;
  const SparseMat& M = model.system().M;
  const SparseMat& D = model.system().D;
  // K, M and D share one CSC pattern (fem::AssembleSystem): the dynamic stiffness entry by entry.
  CSparse A = K.cast<Complex>();
  A.makeCompressed();
  const double w = 2.0 * kPi * f;
  for (Eigen::Index p = 0; p < A.nonZeros(); ++p)
    A.valuePtr()[p] = Complex(K.valuePtr()[p] - w * w * M.valuePtr()[p], w * D.valuePtr()[p]);
  Eigen::SparseLU<CSparse, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(A);
  EXPECT_EQ(lu.info(), Eigen::Success);
  std::vector<Complex> out;
  for (double sj : s) {
    VecX F = VecX::Zero(K.rows());
    const track::RailPoint left = model.LocateOnRail(track::RailSide::kLeft, sj);
    const track::RailPoint right = model.LocateOnRail(track::RailSide::kRight, sj);
    model.AddPointLoad(left, Vec3(0.0, 0.0, -1.0), Vec3::Zero(), &F);
    model.AddPointLoad(right, Vec3(0.0, 0.0, -1.0), Vec3::Zero(), &F);
    const Eigen::VectorXcd u = lu.solve(F.cast<Complex>());
    // u_z at the left rail point: the real and imaginary parts sampled alike (SampleRail is linear).
    const double re = model.SampleRail(left, u.real())[2], im = model.SampleRail(left, u.imag())[2];
    out.push_back(-Complex(re, im));  // downward displacement per downward unit load
  }
  return out;
}

TEST(FlexibleTrackFrf, VerticalWheelLoadOverASinusoidFollowsTheTracksReceptance) {
  // The 1500 kg wheelset with conical wheels (no suspension) at 10 m/s on 60 m of the paper's
  // validation track (literature damping, whole track), over z = a sin(2π s/λ), a = 2 µm.
  const double V = 10.0, amplitude = 2e-6, length = 60.0, spacing = 0.6;
  const double f_s = V / spacing;  // sleeper passing, 16.7 Hz
  struct Case {
    double wavelength;  // m; f = V/λ between sleeper-passing harmonics
  };
  for (const Case c : {Case{0.23}, Case{0.13}}) {
    CoupledModel m = test::FlexibleWheelsetModel(test::ConeSetup(), 1500.0, V, 2.5, length, 1.0, 1e-4);
    m.run.initial_lateral_offset = 0.0;
    m.run.output_every = 1;
    m.contact_parameters.normal.law = contact::NormalDampingLaw::kNone;
    m.irregularities = test::SineVerticalProfile(amplitude, c.wavelength, length);
    LoadRecorder rec;
    const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kFlexible, &rec);
    ASSERT_TRUE(out.completed) << out.failure;
    const double f = V / c.wavelength;
    const double q0 = rec.q.front(), delta0 = rec.penetration.front();
    const double k_H = 1.5 * q0 / delta0;
    const double measured = HarmonicAmplitude(rec.t, rec.q, f, f_s, 0.6) / amplitude;
    // The receptance across one bay where the wheel runs (s from 16 to 35 m): sleeper to sleeper.
    const auto& sleepers = m.track_model->sleepers();
    double s_sleeper = 0.0;
    for (const auto& sl : sleepers)
      if (std::abs(sl.s - 25.0) < std::abs(s_sleeper - 25.0)) s_sleeper = sl.s;
    std::vector<double> s_bay;
    for (int k = 0; k <= 6; ++k) s_bay.push_back(s_sleeper + spacing * k / 6.0);
    const std::vector<std::complex<double>> h = TrackReceptance(*m.track_model, s_bay, f);
    const double w = 2.0 * kPi * f, m_w = 750.0;
    double lo = 1e300, hi = 0.0, mean = 0.0;
    for (const auto& hj : h) {
      const double p = std::abs(1.0 / (1.0 / k_H + hj - 1.0 / (m_w * w * w)));
      lo = std::min(lo, p);
      hi = std::max(hi, p);
      mean += p / static_cast<double>(h.size());
    }
    std::printf(
        "  λ = %.2f m (%.1f Hz): |P|/a = %.4g N/m; linear on the track's receptance %.4g N/m (mean over "
        "the bay; %.4g … %.4g across it), %+.2f %% from the mean; |H_T| %.3g (sleeper), %.3g (mid-span) m/N, "
        "1/k_H %.3g m/N\n",
        c.wavelength, f, measured, mean, lo, hi, 100.0 * (measured / mean - 1.0), std::abs(h.front()), std::abs(h[3]),
        1.0 / k_H);
    // Measured (2026-12-24): −0.25 % (43.5 Hz) and −0.54 % (76.9 Hz) from the mean over the bay,
    // whose receptances spread the linear load by ±1.6 %. Tolerance 1.5 % of the mean: the moving
    // wheel averages the bay, and the Hertz nonlinearity (P/Q0 ≤ 8 %) and the fit's separation
    // from the sleeper harmonics add a few tenths. With the whole wheelset's mass on one wheel
    // (m_w = 1500 kg) the test fails.
    EXPECT_NEAR(measured / mean, 1.0, 0.015 * ferro::test::TolScale()) << "λ = " << c.wavelength;
  }
}

}  // namespace
}  // namespace ferro::cosim
