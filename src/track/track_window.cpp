#include "track/track_window.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::track {

std::optional<TrackSpec> MakeTravellingWindowSpec(const TrackSpec& track, double length, std::string* why) {
  if (track.track_types.size() != 1) {
    *why =
        fmt::format("the track has {} track types (the window must be uniform bay by bay)", track.track_types.size());
    return std::nullopt;
  }
  const auto& right = track.geometry.right.samples;
  const auto& left = track.geometry.left.samples;
  if (right.empty() || left.empty()) {
    *why = "the track has no rail geometry";
    return std::nullopt;
  }
  TrackSpec w = track;
  const Vec3& r0 = right.front().p_W;
  const Vec3& l0 = left.front().p_W;
  w.geometry = MakeStraightTrackGeometry(length, (l0 - r0).norm(), r0.z(), 10.0);
  w.track_types.front().length = length;
  w.track_types.front().first_sleeper.reset();
  w.irregularities = IrregularitySetSpec{};
  w.static_loads.clear();
  w.dynamic_analysis.moving_loads.clear();
  w.dynamic_analysis.output_points.clear();
  w.dynamic_analysis.output_sleepers.clear();
  return w;
}

TravellingWindow::TravellingWindow(const TrackModel& window, const DynamicAnalysisSpec& spec, double s_offset)
    : window_(&window), spec_(spec), s_offset_(s_offset) {
  const auto& sl = window.sleepers();
  FERRO_THROW_UNLESS(sl.size() >= 3, "travelling window: needs at least 3 sleepers");
  bay_ = sl[1].s - sl[0].s;
  const fem::Mesh& mesh = window.mesh();
  const int n_nodes = mesh.num_nodes();
  // Partner of every node one bay ahead (by position; the window is straight along x).
  std::vector<int> order(static_cast<size_t>(n_nodes));
  for (int i = 0; i < n_nodes; ++i) order[static_cast<size_t>(i)] = i;
  auto key = [&](int i) { return mesh.node_p_W[static_cast<size_t>(i)]; };
  // Rail nodes and the sleeper seats under them can coincide (pads of zero length): the node
  // role is part of the key.
  auto role = [&](int i) { return static_cast<int>(mesh.node_role[static_cast<size_t>(i)]); };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (role(a) != role(b)) return role(a) < role(b);
    const Vec3 pa = key(a), pb = key(b);
    if (std::abs(pa.x() - pb.x()) > 1e-9) return pa.x() < pb.x();
    if (std::abs(pa.y() - pb.y()) > 1e-9) return pa.y() < pb.y();
    return pa.z() < pb.z();
  });
  source_dof_.assign(static_cast<size_t>(mesh.num_dofs()), -1);
  const double x_front = window.length() - 1.5 * bay_;  // nodes beyond lack a partner
  for (int i = 0; i < n_nodes; ++i) {
    const Vec3 target = key(i) + Vec3(bay_, 0, 0);
    const int ri = role(i);
    auto it = std::lower_bound(order.begin(), order.end(), target, [&](int a, const Vec3& p) {
      if (role(a) != ri) return role(a) < ri;
      const Vec3 pa = key(a);
      if (std::abs(pa.x() - p.x()) > 1e-9) return pa.x() < p.x();
      if (std::abs(pa.y() - p.y()) > 1e-9) return pa.y() < p.y();
      return pa.z() < p.z() - 1e-9;
    });
    const bool found = it != order.end() && role(*it) == ri && (key(*it) - target).norm() < 1e-9;
    if (!found) {
      FERRO_THROW_UNLESS(key(i).x() > x_front - 1e-9,
                         fmt::format("travelling window: node {} has no partner one bay ahead; the window "
                                     "must be uniform bay by bay",
                                     i));
      continue;
    }
    for (int k = 0; k < fem::kDofsPerNode; ++k)
      source_dof_[static_cast<size_t>(fem::kDofsPerNode * i + k)] = fem::kDofsPerNode * (*it) + k;
  }
  for (const MovingLoadSpec& l : spec_.moving_loads) {
    const double s = l.s0 - s_offset_;
    FERRO_THROW_UNLESS(s >= 0.0 && s <= window.length(), "travelling window: a load starts outside the window");
  }
  const VecX g = spec.include_gravity ? window.gravity_load() : VecX::Zero(mesh.num_dofs());
  f_constant_ = g;
  integrator_.Initialize(window.system().M, window.system().D, window.system().K, g, spec.integrator);
  // Undisturbed track (gravity only) for the entering bays.
  integrator_.SetStaticState(0.0, nullptr, true);
  u_static_ = integrator_.state().u;
  forces_ = [this](double t, const VecX&, const VecX&, VecX* f) { AddLoads(t, f); };
  integrator_.SetStaticState(0.0, forces_, spec.initial_state == InitialState::kStaticGravityAndLoads);
  for (VecX* v : {&su_, &sv_, &sa_, &sf_}) v->setZero(mesh.num_dofs());
}

void TravellingWindow::AddLoads(double t, VecX* f) const {
  for (const MovingLoadSpec& l : spec_.moving_loads) {
    const double s = l.s0 + spec_.speed * t - s_offset_;
    if (s < 0.0 || s > window_->length()) continue;
    window_->AddPointLoad(window_->LocateOnRail(l.rail, s), l.force_T, Vec3::Zero(), f);
  }
}

Vec6 TravellingWindow::SampleUnderLoad(size_t i) const {
  const MovingLoadSpec& l = spec_.moving_loads[i];
  const double s = l.s0 + spec_.speed * state().t - s_offset_;
  return window_->SampleRail(window_->LocateOnRail(l.rail, s), state().u);
}

void TravellingWindow::Shift() {
  const DynamicState& st = integrator_.state();
  // Each node takes the deviation from the undisturbed state (u_static, the window under gravity
  // alone) of the node one bay ahead, and keeps its own undisturbed state: away from the ends
  // u_static is the same one bay apart, but near the free ends it is not. The nodes entering at
  // the front have no partner and keep their own state: the rails' deflection bowl reaches the
  // window's ends (6 µm of 0.74 mm at 20 m on the paper's soft foundation), and setting them to
  // u_static put a step of that size into the rails at every shift, which rang in the rails'
  // stiff rotations (1.5e-3 rad at the first iteration of every later step, 1.7 more iterations
  // per step in the Manchester vehicle 1 run).
  for (size_t i = 0; i < source_dof_.size(); ++i) {
    const int j = source_dof_[i];
    const auto ii = static_cast<Eigen::Index>(i);
    su_[ii] = j >= 0 ? u_static_[ii] + (st.u[j] - u_static_[j]) : st.u[ii];
    sv_[ii] = j >= 0 ? st.u_dot[j] : st.u_dot[ii];
    sa_[ii] = j >= 0 ? st.u_ddot[j] : st.u_ddot[ii];
  }
  s_offset_ += bay_;
  sf_.setZero();
  if (spec_.moving_loads.empty()) {
    // Co-simulation: the external (contact) forces of t_n move with the track (HHT and
    // generalised-α weight them into the next step).
    for (size_t i = 0; i < source_dof_.size(); ++i) {
      const int j = source_dof_[i];
      if (j >= 0) sf_[static_cast<Eigen::Index>(i)] = st.f[j] - f_constant_[j];
    }
  } else {
    AddLoads(st.t, &sf_);
  }
  integrator_.SetState(st.t, su_, sv_, sa_, sf_);
  ++shifts_;
}

StepReport TravellingWindow::Step() {
  double s_min = 1e300;
  for (const MovingLoadSpec& l : spec_.moving_loads)
    s_min = std::min(s_min, l.s0 + spec_.speed * state().t - s_offset_);
  if (s_min > 0.5 * window_->length() + bay_) Shift();
  return integrator_.Step(forces_);
}

StepReport TravellingWindow::StepCoupled(const ExternalForceFn& contact, double s_centre) {
  FERRO_THROW_UNLESS(spec_.moving_loads.empty(), "travelling window: StepCoupled with moving loads");
  // Each shift moves the window one bay; a vehicle advances far less than a bay per step, so
  // this loop runs at most once except after a jump of s_centre.
  int guard = 0;
  while (s_centre - s_offset_ > 0.5 * window_->length() + bay_) {
    Shift();
    FERRO_THROW_UNLESS(++guard < 100000, "travelling window: runaway shift");
  }
  return integrator_.Step(contact);
}

void TravellingWindow::RestoreState(double s_offset, int shifts, const DynamicState& state) {
  s_offset_ = s_offset;
  shifts_ = shifts;
  integrator_.RestoreState(state);
}

void TravellingWindow::SetStaticStateWithLoads(double t, const ExternalForceFn& loads) {
  integrator_.SetStaticState(t, loads, true);
}

}  // namespace ferro::track
