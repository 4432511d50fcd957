#include "track/moving_loads.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::track {
namespace {

/* Displacement of attachment point P = node + offset: u + θ × offset (small rotations). */
Vec6 PointMotion(fem::NodeIndex n, const Vec3& offset, const VecX& x) {
  Vec6 r = Vec6::Zero();
  if (n.is_ground()) return r;
  const Eigen::Index d = fem::kDofsPerNode * n.value;
  const Vec3 t = x.segment<3>(d);
  const Vec3 th = x.segment<3>(d + 3);
  r.head<3>() = t + th.cross(offset);
  r.tail<3>() = th;
  return r;
}

}  // namespace

MovingLoadSet::MovingLoadSet(const TrackModel& model, std::vector<MovingLoadSpec> loads, double speed)
    : model_(&model), loads_(std::move(loads)), speed_(speed) {
  for (const MovingLoadSpec& l : loads_) {
    if (!(l.s0 >= 0.0 && l.s0 <= model.length())) {
      throw InputError(
          fmt::format("{}:{}:{}: error: moving load '{}': s0 outside the track; expected a "
                      "number in [0, {}] m, got {}",
                      l.where.file, l.where.line, l.where.column, l.name, model.length(), l.s0));
    }
  }
}

bool MovingLoadSet::OnTrack(size_t i, double t) const {
  const double s = Position(i, t);
  return s >= 0.0 && s <= model_->length();
}

void MovingLoadSet::AddForces(double t, VecX* f) const {
  for (size_t i = 0; i < loads_.size(); ++i) {
    if (!OnTrack(i, t)) continue;
    const RailPoint p = model_->LocateOnRail(loads_[i].rail, Position(i, t));
    model_->AddPointLoad(p, loads_[i].force_T, Vec3::Zero(), f);
  }
}

Vec6 SampleRailAt(const TrackModel& model, RailSide side, double s, const VecX& u) {
  return model.SampleRail(model.LocateOnRail(side, s), u);
}

Vec3 CalcSpringForceOnNode1(const fem::SpringElement& e, const VecX& u, const VecX& u_dot) {
  const Vec6 du = PointMotion(e.n2, e.offset2_W, u) - PointMotion(e.n1, e.offset1_W, u);
  const Vec6 dv = PointMotion(e.n2, e.offset2_W, u_dot) - PointMotion(e.n1, e.offset1_W, u_dot);
  const Vec3 du_S = e.R_WS.transpose() * du.head<3>();
  const Vec3 dv_S = e.R_WS.transpose() * dv.head<3>();
  const Vec3 f_S = e.stiffness.head<3>().cwiseProduct(du_S) + e.damping.head<3>().cwiseProduct(dv_S);
  return e.R_WS * f_S;
}

SleeperProbe::SleeperProbe(const TrackModel& model, double s) : model_(&model) {
  const auto& sl = model.sleepers();
  FERRO_THROW_UNLESS(!sl.empty(), "the track has no sleepers");
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < sl.size(); ++i) {
    if (std::abs(sl[i].s - s) < best) {
      best = std::abs(sl[i].s - s);
      index_ = static_cast<int>(i);
    }
  }
  const SleeperInfo& info = sl[static_cast<size_t>(index_)];
  s_ = info.s;
  const auto& springs = model.mesh().springs;
  for (size_t e = 0; e < springs.size(); ++e) {
    const fem::SpringElement& sp = springs[e];
    if (sp.group == kGroupPad) {
      const bool has_right = sp.n1 == info.rail_right || sp.n2 == info.rail_right;
      const bool has_left = sp.n1 == info.rail_left || sp.n2 == info.rail_left;
      if (has_right) pad_right_ = static_cast<int>(e);
      if (has_left) pad_left_ = static_cast<int>(e);
    } else if (sp.group == kGroupFoundation) {
      for (const fem::NodeIndex& n : info.nodes)
        if (sp.n1 == n || sp.n2 == n) foundations_.push_back(static_cast<int>(e));
    }
  }
  FERRO_DEMAND(pad_right_ >= 0 && pad_left_ >= 0);
}

SleeperForces SleeperProbe::Calc(const VecX& u, const VecX& u_dot) const {
  const auto& springs = model_->mesh().springs;
  const SleeperInfo& info = model_->sleepers()[static_cast<size_t>(index_)];
  SleeperForces out;
  // Force on the rail node: if the rail is n1, the spring's force on n1; else minus it.
  auto on_rail = [&](int e, fem::NodeIndex rail) {
    const fem::SpringElement& sp = springs[static_cast<size_t>(e)];
    const Vec3 f1 = CalcSpringForceOnNode1(sp, u, u_dot);
    return sp.n1 == rail ? f1 : Vec3(-f1);
  };
  out.pad_right_W = on_rail(pad_right_, info.rail_right);
  out.pad_left_W = on_rail(pad_left_, info.rail_left);
  for (int e : foundations_) {
    const fem::SpringElement& sp = springs[static_cast<size_t>(e)];
    const Vec3 f1 = CalcSpringForceOnNode1(sp, u, u_dot);
    out.foundation_W += sp.n2.is_ground() ? f1 : Vec3(-f1);
  }
  return out;
}

}  // namespace ferro::track
