#include "track/track_modes.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>

#include "common/error.h"

namespace ferro::track {
namespace {

/* (K − σM)⁻¹ x for Spectra's shift-invert mode, with a sparse LDLᵀ factorisation. */
class ShiftInvertOp {
 public:
  using Scalar = double;
  ShiftInvertOp(const SparseMat& K, const SparseMat& M) : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    SparseMat A = K_ - sigma * M_;
    ldlt_.compute(A);
    if (ldlt_.info() != Eigen::Success)
      throw NumericalError(
          fmt::format("modes: K − σM cannot be factorised at σ = {} (rad/s)²; "
                      "if σ = 0 the track is a mechanism; else move the shift",
                      sigma));
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const VecX> x(x_in, K_.rows());
    Eigen::Map<VecX> y(y_out, K_.rows());
    y = ldlt_.solve(x);
  }

 private:
  const SparseMat& K_;
  const SparseMat& M_;
  Eigen::SimplicialLDLT<SparseMat, Eigen::Lower> ldlt_;
};

}  // namespace

double PinnedPinnedFrequency(double EI, double mass_per_length, double spacing) {
  return std::numbers::pi / (2.0 * spacing * spacing) * std::sqrt(EI / mass_per_length);
}

ModalResult CalcModes(const SparseMat& K, const SparseMat& M, int num_modes, double shift_hz) {
  const int n = static_cast<int>(K.rows());
  FERRO_THROW_UNLESS(num_modes >= 1 && num_modes < n - 1,
                     fmt::format("modes: expected 1 <= num_modes < {}, got {}", n - 1, num_modes));
  const double w = 2.0 * std::numbers::pi * shift_hz;
  // A small negative shift keeps K − σM positive definite when looking for the lowest modes.
  const double sigma = shift_hz > 0.0 ? w * w : -1.0;
  ShiftInvertOp op(K, M);
  Spectra::SparseSymMatProd<double> bop(M);
  const int ncv = std::min(n, std::max(2 * num_modes + 1, num_modes + 20));
  Spectra::SymGEigsShiftSolver<ShiftInvertOp, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, num_modes, ncv, sigma);
  solver.init();
  const Eigen::Index nconv =
      solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful || nconv < num_modes) {
    throw NumericalError(
        fmt::format("modes: Lanczos converged {} of {} eigenpairs; try fewer modes or a shift", nconv, num_modes));
  }
  ModalResult r;
  const VecX lambda = solver.eigenvalues();
  const MatX vecs = solver.eigenvectors();
  r.frequencies_hz.resize(num_modes);
  r.shapes.resize(n, num_modes);
  for (int i = 0; i < num_modes; ++i) {
    r.frequencies_hz[i] = std::sqrt(std::max(0.0, lambda[i])) / (2.0 * std::numbers::pi);
    VecX phi = vecs.col(i);
    phi /= std::sqrt(phi.dot(M * phi));
    r.shapes.col(i) = phi;
  }
  r.lanczos_iterations = static_cast<int>(solver.num_iterations());
  return r;
}

ModeCharacter ClassifyMode(const TrackModel& model, const VecX& shape) {
  // Kinetic-energy shares φ_i (Mφ)_i by part (rail, sleeper) and motion (ux, uy, uz, rotations).
  const SparseMat& M = model.system().M;
  const VecX Mphi = M * shape;
  double total = 0.0;
  double bins[2][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}};
  const auto& roles = model.mesh().node_role;
  for (int i = 0; i < shape.size(); ++i) {
    const double e = shape[i] * Mphi[i];
    total += e;
    const fem::NodeRole role = roles[static_cast<size_t>(i / fem::kDofsPerNode)];
    const int part = (role == fem::NodeRole::kRailLeft || role == fem::NodeRole::kRailRight) ? 0 : 1;
    bins[part][std::min(i % fem::kDofsPerNode, 3)] += e;
  }
  ModeCharacter c;
  if (total <= 0.0) return c;
  c.rail_vertical = bins[0][2] / total;
  c.rail_lateral = bins[0][1] / total;
  c.sleeper_vertical = bins[1][2] / total;
  static const char* kPart[2] = {"rail", "sleeper"};
  static const char* kMotion[4] = {"longitudinal", "lateral", "vertical", "rotation"};
  int bp = 0, bm = 0;
  for (int p = 0; p < 2; ++p)
    for (int m = 0; m < 4; ++m)
      if (bins[p][m] > bins[bp][bm]) {
        bp = p;
        bm = m;
      }
  c.label = std::string(kPart[bp]) + " " + kMotion[bm];
  if (bins[bp][bm] / total < 0.5) c.label += " (mixed)";
  return c;
}

ReceptanceResult CalcReceptance(const TrackModel& model, const ReceptanceSpec& spec,
                                const std::function<void(int, int)>& progress) {
  using Complex = std::complex<double>;
  using CSparse = Eigen::SparseMatrix<Complex, Eigen::ColMajor, int>;
  FERRO_THROW_UNLESS(spec.f_min_hz > 0.0 && spec.f_max_hz > spec.f_min_hz && spec.num_frequencies >= 2,
                     "receptance: expected 0 < f_min < f_max and >= 2 frequencies");
  ReceptanceResult out;
  const auto& sleepers = model.sleepers();
  FERRO_THROW_UNLESS(sleepers.size() >= 2, "receptance: the track needs at least two sleepers");
  const double s_target = spec.s.value_or(0.5 * model.length());
  size_t is = 0;
  for (size_t i = 0; i < sleepers.size(); ++i)
    if (std::abs(sleepers[i].s - s_target) < std::abs(sleepers[is].s - s_target)) is = i;
  if (is + 1 >= sleepers.size()) is = sleepers.size() - 2;
  out.sleeper_s = sleepers[is].s;
  const double mid = 0.5 * (sleepers[is].s + sleepers[is + 1].s);
  // Nearest rail node to the mid-span.
  const auto& ns = model.rail_node_s(spec.rail);
  const auto& nodes = model.rail_nodes(spec.rail);
  size_t im = 0, isl = 0;
  for (size_t i = 0; i < ns.size(); ++i) {
    if (std::abs(ns[i] - mid) < std::abs(ns[im] - mid)) im = i;
    if (std::abs(ns[i] - out.sleeper_s) < std::abs(ns[isl] - out.sleeper_s)) isl = i;
  }
  out.mid_span_s = ns[im];
  const int node_sl = nodes[isl].value, node_mid = nodes[im].value;
  struct Probe {
    const char* name;
    int node;
    double s;
    int dir;
  };
  const Probe probes[4] = {{"vertical_above_sleeper", node_sl, ns[isl], 2},
                           {"vertical_mid_span", node_mid, ns[im], 2},
                           {"lateral_above_sleeper", node_sl, ns[isl], 1},
                           {"lateral_mid_span", node_mid, ns[im], 1}};
  for (const Probe& p : probes) {
    ReceptanceCurve c;
    c.name = p.name;
    c.s = p.s;
    c.direction = p.dir;
    out.curves.push_back(c);
  }
  const SparseMat& K = model.system().K;
  const SparseMat& M = model.system().M;
  const SparseMat& D = model.system().D;
  const int n = static_cast<int>(K.rows());
  CSparse A = K.cast<Complex>();
  A.makeCompressed();
  Eigen::SparseLU<CSparse, Eigen::COLAMDOrdering<int>> lu;
  lu.analyzePattern(A);
  Eigen::Matrix<Complex, Eigen::Dynamic, 4> rhs = Eigen::Matrix<Complex, Eigen::Dynamic, 4>::Zero(n, 4);
  for (int j = 0; j < 4; ++j) rhs(fem::kDofsPerNode * probes[j].node + probes[j].dir, j) = 1.0;
  const double lf0 = std::log(spec.f_min_hz), lf1 = std::log(spec.f_max_hz);
  for (int k = 0; k < spec.num_frequencies; ++k) {
    const double f = std::exp(lf0 + (lf1 - lf0) * k / (spec.num_frequencies - 1));
    const double w = 2.0 * std::numbers::pi * f;
    Complex* a = A.valuePtr();
    for (Eigen::Index p = 0; p < A.nonZeros(); ++p)
      a[p] = Complex(K.valuePtr()[p] - w * w * M.valuePtr()[p], w * D.valuePtr()[p]);
    lu.factorize(A);
    if (lu.info() != Eigen::Success)
      throw NumericalError(fmt::format("receptance: the dynamic stiffness is singular at {:.2f} Hz", f));
    const Eigen::Matrix<Complex, Eigen::Dynamic, 4> x = lu.solve(rhs);
    out.frequencies_hz.push_back(f);
    for (int j = 0; j < 4; ++j) {
      const Complex h = x(fem::kDofsPerNode * probes[j].node + probes[j].dir, j);
      out.curves[static_cast<size_t>(j)].magnitude.push_back(std::abs(h));
      out.curves[static_cast<size_t>(j)].phase_deg.push_back(std::arg(h) * 180.0 / std::numbers::pi);
    }
    if (progress) progress(k + 1, spec.num_frequencies);
  }
  // The rail's EI (vertical) and mass per length from the first rail beam's section.
  const auto& beam = model.mesh().beams[static_cast<size_t>(model.rail_beams(spec.rail).front())];
  const fem::BeamSection& sec = model.mesh().beam_sections[static_cast<size_t>(beam.section)];
  const double spacing = sleepers[is + 1].s - sleepers[is].s;
  out.pinned_pinned_hz = PinnedPinnedFrequency(sec.E * sec.Iy, sec.density * sec.A, spacing);
  out.pinned_pinned_lateral_hz = PinnedPinnedFrequency(sec.E * sec.Iz, sec.density * sec.A, spacing);
  // Local maxima of |H| and their attribution (within 10 % of the span formulas at mid-span; the
  // pinned–pinned wave has its nodes at the sleepers, so it shows at mid-span only).
  for (const ReceptanceCurve& c : out.curves) {
    const bool lateral = c.direction == 1;
    const double f_pp = lateral ? out.pinned_pinned_lateral_hz : out.pinned_pinned_hz;
    const std::string suffix = lateral ? " (lateral)" : "";
    const bool mid_span = c.name.find("mid_span") != std::string::npos;
    bool first_low = true;
    for (size_t k = 1; k + 1 < c.magnitude.size(); ++k) {
      if (!(c.magnitude[k] > c.magnitude[k - 1] && c.magnitude[k] >= c.magnitude[k + 1])) continue;
      Resonance r;
      r.curve = c.name;
      r.frequency_hz = out.frequencies_hz[k];
      r.magnitude = c.magnitude[k];
      const double f = r.frequency_hz;
      if (mid_span && std::abs(f / f_pp - 1.0) < 0.1) {
        r.feature = "pinned-pinned" + suffix;
      } else if (mid_span && std::abs(f / (ReceptanceResult::kClampedToPinned * f_pp) - 1.0) < 0.1) {
        r.feature = "clamped span" + suffix;
      } else if (f < 0.6 * f_pp) {
        // Below the span resonances: the lowest peak is the track on its foundation, the next
        // the rail on its pads.
        r.feature = (first_low ? "track on foundation" : "rail on pads") + suffix;
        first_low = false;
      }
      out.resonances.push_back(r);
    }
  }
  return out;
}

}  // namespace ferro::track
