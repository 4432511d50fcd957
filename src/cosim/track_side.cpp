#include "cosim/track_side.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::cosim {

namespace {
track::RailSide RailOf(int w) { return (w % 2 == 0) ? track::RailSide::kLeft : track::RailSide::kRight; }
}  // namespace

FlexibleTrack::FlexibleTrack(const track::TrackModel& model, const track::IntegratorSpec& integrator,
                             bool include_gravity, bool window, double s_offset)
    : model_(&model), integrator_spec_(integrator), include_gravity_(include_gravity) {
  if (window) {
    track::DynamicAnalysisSpec spec;
    spec.integrator = integrator;
    spec.include_gravity = include_gravity;
    spec.initial_state = track::InitialState::kStaticGravity;
    window_ = std::make_unique<track::TravellingWindow>(model, spec, s_offset);
  } else {
    whole_ = std::make_unique<track::NewmarkIntegrator>();
    const VecX g = include_gravity ? model.gravity_load() : VecX::Zero(model.mesh().num_dofs());
    whole_->Initialize(model.system().M, model.system().D, model.system().K, g, integrator);
    whole_->SetStaticState(0.0, nullptr, true);
    s_offset_whole_ = 0.0;
  }
  BuildFlexibilityTable();
  for (const track::SleeperInfo& sl : model.sleepers()) {
    sleeper_probes_.emplace_back(model, sl.s);
    sleeper_s_.push_back(sleeper_probes_.back().s());
  }
  FERRO_DEMAND(std::is_sorted(sleeper_s_.begin(), sleeper_s_.end()));
  contact_fn_ = [this](double, const VecX& u, const VecX& u_dot, VecX* f) {
    Sample(u, u_dot, exchange_);
    vehicle_->CalcLoads(exchange_);
    Relax(exchange_);
    AddLoads(*exchange_, f);
  };
}

const track::DynamicState& FlexibleTrack::state() const { return window_ ? window_->state() : whole_->state(); }

void FlexibleTrack::SaveState(const std::string& prefix, StateArchive* a) const {
  const track::DynamicState& st = state();
  a->PutNumber(prefix + "t", st.t);
  a->PutInteger(prefix + "step", st.step);
  a->PutVector(prefix + "u", st.u);
  a->PutVector(prefix + "u_dot", st.u_dot);
  a->PutVector(prefix + "u_ddot", st.u_ddot);
  a->PutVector(prefix + "f", st.f);
  a->PutNumber(prefix + "s_offset", s_offset());
  a->PutInteger(prefix + "shifts", window_ ? window_->shifts() : 0);
  a->PutBytes(prefix + "applied", applied_);
  a->PutBytes(prefix + "newton", newton_);
  a->PutBytes(prefix + "residual", residual_);
  a->PutBytes(prefix + "last", last_);
  a->PutBytes(prefix + "before_last", before_last_);
  a->PutInteger(prefix + "history_steps", history_steps_);
}

void FlexibleTrack::RestoreState(const std::string& prefix, const StateArchive& a) {
  track::DynamicState st = state();
  st.t = a.Number(prefix + "t");
  st.step = a.Integer(prefix + "step");
  a.GetVector(prefix + "u", &st.u);
  a.GetVector(prefix + "u_dot", &st.u_dot);
  a.GetVector(prefix + "u_ddot", &st.u_ddot);
  a.GetVector(prefix + "f", &st.f);
  if (window_) {
    window_->RestoreState(a.Number(prefix + "s_offset"), static_cast<int>(a.Integer(prefix + "shifts")), st);
  } else {
    whole_->RestoreState(st);
  }
  a.GetBytes(prefix + "applied", &applied_);
  a.GetBytes(prefix + "newton", &newton_);
  a.GetBytes(prefix + "residual", &residual_);
  a.GetBytes(prefix + "last", &last_);
  a.GetBytes(prefix + "before_last", &before_last_);
  history_steps_ = a.Integer(prefix + "history_steps");
}

double FlexibleTrack::s_offset() const { return window_ ? window_->s_offset() : s_offset_whole_; }

double FlexibleTrack::WindowS(double s) const {
  const double sw = s - s_offset();
  if (!(sw >= 0.0 && sw <= model_->length())) {
    throw NumericalError(fmt::format(
        "t = {:.4f} s: a wheel at s = {:.3f} m is outside the {} (s = {:.3f} … {:.3f} m); the vehicle has run "
        "off the track model",
        state().t, s, window_ ? "track window" : "track", s_offset(), s_offset() + model_->length()));
  }
  return sw;
}

void FlexibleTrack::Sample(const VecX& u, const VecX& u_dot, ExchangeBuffers* x) const {
  for (int w = 0; w < x->n_wheels; ++w) {
    const double s = x->stations[static_cast<size_t>(w)];
    const track::RailPoint p = model_->LocateOnRail(RailOf(w), WindowS(s));
    const Vec6 d = model_->SampleRail(p, u);
    const Vec6 v = model_->SampleRail(p, u_dot);
    const Mat3 R_TW = p.R_WT.transpose();
    RailKinematics& k = x->rail[static_cast<size_t>(w)];
    k.s = s;
    k.d_T = R_TW * d.head<3>();
    k.theta_T = R_TW * d.tail<3>();
    k.d_dot_T = R_TW * v.head<3>();
    k.theta_dot_T = R_TW * v.tail<3>();
  }
}

void FlexibleTrack::CalcSleeperLoads(const std::array<double, kMaxWheels>& stations, int n_wheels,
                                     std::array<SleeperLoad, kMaxWheels>* out) const {
  if (sleeper_s_.empty()) return;
  const track::DynamicState& st = state();
  for (int w = 0; w < n_wheels; ++w) {
    const double s = WindowS(stations[static_cast<size_t>(w)]);
    // The nearest sleeper: the first at or after s, or the one before it.
    auto it = std::lower_bound(sleeper_s_.begin(), sleeper_s_.end(), s);
    if (it == sleeper_s_.end() || (it != sleeper_s_.begin() && s - *(it - 1) < *it - s)) --it;
    const auto i = static_cast<size_t>(it - sleeper_s_.begin());
    const track::SleeperForces f = sleeper_probes_[i].Calc(st.u, st.u_dot);
    const Mat3 R_TW = model_->LocateOnRail(RailOf(w), sleeper_s_[i]).R_WT.transpose();
    const Vec3 pad_T = R_TW * (w % 2 == 0 ? f.pad_left_W : f.pad_right_W);
    SleeperLoad& l = (*out)[static_cast<size_t>(w)];
    l.s = sleeper_s_[i] + s_offset();
    l.pad_lateral = pad_T.y();
    l.pad_vertical = pad_T.z();
    l.foundation = (R_TW * f.foundation_W).z();
  }
}

void FlexibleTrack::AddLoads(const ExchangeBuffers& x, VecX* f) const {
  for (int w = 0; w < x.n_wheels; ++w) {
    const RailLoad& load = x.loads[static_cast<size_t>(w)];
    for (int c = 0; c < load.count; ++c) {
      const RailContactLoad& cl = load.contacts[static_cast<size_t>(c)];
      model_->AddPointLoad(model_->LocateOnRail(RailOf(w), WindowS(cl.s)), cl.f_T, cl.m_T, f);
    }
  }
}

void FlexibleTrack::InitializeStatic(const ExchangeBuffers& x) {
  ExchangeBuffers copy = x;
  auto loads = [this, &copy](double, const VecX&, const VecX&, VecX* f) { AddLoads(copy, f); };
  if (window_) {
    window_->SetStaticStateWithLoads(0.0, loads);
  } else {
    whole_->SetStaticState(0.0, loads, true);
  }
}

void FlexibleTrack::BuildFlexibilityTable() {
  // G(ξ): the rail's response (d, θ in T) at a point of a bay to a unit load there within one
  // step, ∂u/∂f = (1 − α_f)·βΔt²·K_eff⁻¹, sampled over one bay near the middle of the model,
  // for both rails. On a uniform track it is the same in every bay away from the ends.
  const track::NewmarkIntegrator& integ = window_ ? window_->integrator() : *whole_;
  const track::SchemeCoefficients& c = integ.coefficients();
  const double h = integ.time_step();
  const double scale = (1.0 - c.alpha_f) * c.beta * h * h;
  Eigen::SimplicialLDLT<SparseMat, Eigen::Lower> ldlt(integ.K_eff());
  FERRO_THROW_UNLESS(ldlt.info() == Eigen::Success, "flexibility table: K_eff is not positive definite");
  const auto& sl = model_->sleepers();
  FERRO_THROW_UNLESS(sl.size() >= 3, "flexibility table: too few sleepers");
  const size_t mid = sl.size() / 2;
  bay_start_ = sl[mid].s;
  bay_ = sl[mid + 1].s - sl[mid].s;
  VecX f = VecX::Zero(num_dofs()), u(num_dofs());
  for (int side = 0; side < 2; ++side) {
    const track::RailSide rs = side == 0 ? track::RailSide::kLeft : track::RailSide::kRight;
    for (int g = 0; g < kGrid; ++g) {
      const track::RailPoint p = model_->LocateOnRail(rs, bay_start_ + bay_ * g / kGrid);
      const Mat3 R_TW = p.R_WT.transpose();
      Mat6& G = flexibility_[static_cast<size_t>(side)][static_cast<size_t>(g)];
      for (int j = 0; j < 6; ++j) {
        f.setZero();
        const Vec3 e = Vec3::Unit(j % 3);
        model_->AddPointLoad(p, j < 3 ? e : Vec3::Zero(), j < 3 ? Vec3::Zero() : e, &f);
        u = ldlt.solve(f);
        const Vec6 d = model_->SampleRail(p, u);
        G.col(j).head<3>() = scale * (R_TW * d.head<3>());
        G.col(j).tail<3>() = scale * (R_TW * d.tail<3>());
      }
    }
  }
}

Mat6 FlexibleTrack::FlexibilityAt(int w, double s) const {
  const double phase = std::fmod(std::fmod(s - s_offset() - bay_start_, bay_) + bay_, bay_) / bay_ * kGrid;
  const int g0 = std::min(kGrid - 1, static_cast<int>(phase));
  const int g1 = (g0 + 1) % kGrid;
  const double t = phase - g0;
  const auto& table = flexibility_[static_cast<size_t>(w % 2)];
  return (1.0 - t) * table[static_cast<size_t>(g0)] + t * table[static_cast<size_t>(g1)];
}

void FlexibleTrack::Relax(ExchangeBuffers* x) {
  // Why not plain fixed-point iterations: the contact forces depend on the rail's velocity
  // through the creepages (ξ = Δv/V), and within a Newmark step Δv = γ/(βΔt)·Δu, so the creep
  // forces act on the rail like a stiffness f22·γ/(βΔtV) — several times the rail head's own
  // dynamic stiffness in torsion — and the plain iteration between the track and the contact
  // diverges. Each wheel's load L is instead updated by Newton's method on the interface,
  // L ← L + (I − J G)⁻¹ (L̃ − L), with J = ∂L̃/∂(rail d, θ) from the vehicle (at the first
  // iteration of the step) and G the rail's one-step flexibility at the wheel (table above).
  // The wheels are coupled only through the track far away (2.7 m and more apart: no bending
  // wave crosses that in one step), so the block-diagonal Newton converges in 2–3 iterations.
  // The vector is each wheel's resultant (force, and moment about the rail axis at the
  // force-weighted contact position).
  ++iteration_;
  for (int w = 0; w < x->n_wheels; ++w) {
    RailLoad& load = x->loads[static_cast<size_t>(w)];
    double s_mean = 0.0;
    const Vec6 h = RailLoadResultant(load, x->stations[static_cast<size_t>(w)], &s_mean);
    Vec6& L = applied_[static_cast<size_t>(w)];
    const bool fresh_jacobian = x->want_jacobian[static_cast<size_t>(w)];
    if (fresh_jacobian) {
      const Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> J(
          x->jacobian[static_cast<size_t>(w)].data());
      const Mat6 A = Mat6::Identity() - J * FlexibilityAt(w, s_mean);
      newton_[static_cast<size_t>(w)] = A.partialPivLu().inverse();
    }
    if (iteration_ == 1) {
      // The prediction of the contact forces (paper §8): extrapolated from the last two steps
      // (the loads of the predicted rail, h, when there is no history yet).
      L = history_steps_ >= 2 ? Vec6(2.0 * last_[static_cast<size_t>(w)] - before_last_[static_cast<size_t>(w)]) : h;
      residual_[static_cast<size_t>(w)] = 1e300;
      x->want_jacobian[static_cast<size_t>(w)] = false;
    } else {
      const double r = (h - L).lpNorm<Eigen::Infinity>();
      L += newton_[static_cast<size_t>(w)] * (h - L);
      // Slow convergence (the Jacobian of the step's start no longer fits, e.g. a second
      // contact that took load): ask the vehicle for the Jacobian at the next iterate.
      x->want_jacobian[static_cast<size_t>(w)] = iteration_ > 2 && r > 0.3 * residual_[static_cast<size_t>(w)];
      residual_[static_cast<size_t>(w)] = r;
    }
    load.count = 1;
    RailContactLoad& cl = load.contacts[0];
    cl.s = s_mean;
    cl.f_T = L.head<3>();
    cl.m_T = L.tail<3>();
    for (int c = 1; c < kMaxContactsPerRailLoad; ++c) load.contacts[static_cast<size_t>(c)] = {};
  }
}

double FlexibleTrack::Energy() const {
  const track::DynamicState& st = state();
  const auto& sys = model_->system();
  const VecX Mv = sys.M * st.u_dot;  // full symmetric storage (fem/assembly.h)
  const VecX Ku = sys.K * st.u;
  double e = 0.5 * st.u_dot.dot(Mv) + 0.5 * st.u.dot(Ku);
  if (include_gravity_) e -= model_->gravity_load().dot(st.u);
  return e;
}

track::StepReport FlexibleTrack::Step(VehicleEndpoint* vehicle, ExchangeBuffers* x) {
  vehicle_ = vehicle;
  exchange_ = x;
  iteration_ = 0;
  const track::SchemeCoefficients& co = window_ ? window_->integrator().coefficients() : whole_->coefficients();
  x->want_jacobian.fill(true);
  x->velocity_factor = co.gamma / (co.beta * integrator_spec_.time_step);
  const double t1 = state().t + integrator_spec_.time_step;
  vehicle->BeginStep(t1, x);
  double s_centre = 0.0;
  for (int w = 0; w < x->n_wheels; ++w) s_centre += x->stations[static_cast<size_t>(w)];
  s_centre /= std::max(1, x->n_wheels);
  track::StepReport report;
  try {
    report = window_ ? window_->StepCoupled(contact_fn_, s_centre) : whole_->Step(contact_fn_);
  } catch (const NumericalError& e) {
    throw NumericalError(fmt::format("flexible track: {}", e.what()));
  }
  for (int w = 0; w < x->n_wheels; ++w) {
    before_last_[static_cast<size_t>(w)] = last_[static_cast<size_t>(w)];
    last_[static_cast<size_t>(w)] = applied_[static_cast<size_t>(w)];
  }
  ++history_steps_;
  SampleState(x);
  CalcSleeperLoads(x->stations, x->n_wheels, &x->sleepers);
  vehicle->EndStep(*x);
  return report;
}

}  // namespace ferro::cosim
