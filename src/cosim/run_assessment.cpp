#include "cosim/run_assessment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "assessment/comfort_weightings.h"
#include "assessment/signal_statistics.h"
#include "common/error.h"
#include "math/rotation.h"
#include "multibody/euler_parameters.h"
#include "multibody/state_layout.h"

namespace ferro::cosim {
namespace {

/* Rotation R_WB of body b. */
Mat3 BodyRotation(const multibody::State& s, int b) {
  return multibody::RotationFromEulerParameters(multibody::EulerParameters(s.q, multibody::BodyIndex(b)));
}

/* Grows every buffer to `rows` rows, keeping the recorded ones (only when a run outlasts the
   capacity it announced). */
void Grow(RunHistory* h, Eigen::Index rows) {
  h->t_s.conservativeResize(rows);
  h->s_m.conservativeResize(rows, Eigen::NoChange);
  h->y_n.conservativeResize(rows, Eigen::NoChange);
  h->q_n.conservativeResize(rows, Eigen::NoChange);
  h->floor_m_s2.conservativeResize(rows, Eigen::NoChange);
  h->bogie_m_s2.conservativeResize(rows, Eigen::NoChange);
  h->bogie_over_axle_m_s2.conservativeResize(rows, Eigen::NoChange);
  h->lateral_m.conservativeResize(rows, Eigen::NoChange);
  h->yaw_rad.conservativeResize(rows, Eigen::NoChange);
  h->contact_angle_rad.conservativeResize(rows, Eigen::NoChange);
}

/* |curvature| of the track centreline at s, 1/m, from the heading of T over ±h. */
double AbsCurvature(const TrackReference& ref, double s, double h) {
  const Vec3 t0 = ref.FrameAt(s - h).linear().col(0);
  const Vec3 t1 = ref.FrameAt(s + h).linear().col(0);
  return t0.cross(t1).norm() / (2.0 * h);
}

}  // namespace

std::array<Vec3, kFloorPoints> CarbodyMeasuringPoints(const CoupledModel& model, double height_V) {
  std::array<Vec3, kFloorPoints> points{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const size_t nw = model.wheelsets.size();
  if (model.carbody < 0 || nw < 2) return points;
  const multibody::BodyIndex c{model.carbody};
  const VecX& q0 = model.vehicle_initial.q;
  const Vec3 p_c = multibody::Position(q0, c);
  const Mat3 R = math::RotationFromEulerParameters(multibody::EulerParameters(q0, c));
  const auto ws_x = [&](size_t k) {
    return (R.transpose() * (multibody::Position(q0, multibody::BodyIndex{model.wheelsets[k]}) - p_c)).x();
  };
  const size_t half = nw / 2;
  double front = 0.0, rear = 0.0;
  for (size_t k = 0; k < half; ++k) front += ws_x(k) / static_cast<double>(half);
  for (size_t k = nw - half; k < nw; ++k) rear += ws_x(k) / static_cast<double>(half);
  points[0] = Vec3(front, 0, height_V);
  points[1] = Vec3(0, 0, height_V);
  points[2] = Vec3(rear, 0, height_V);
  return points;
}

std::vector<AxleBogieFrame> BogieFramesOverWheelsets(const CoupledModel& model) {
  std::vector<AxleBogieFrame> out(model.wheelsets.size());
  if (model.bogie_frames.empty()) return out;
  const VecX& q0 = model.vehicle_initial.q;
  for (size_t k = 0; k < model.wheelsets.size(); ++k) {
    const Vec3 p_ws = multibody::Position(q0, multibody::BodyIndex{model.wheelsets[k]});
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t b = 0; b < model.bogie_frames.size(); ++b) {
      const multibody::BodyIndex g{model.bogie_frames[b]};
      const Vec3 d = p_ws - multibody::Position(q0, g);
      if (std::abs(d.x()) >= nearest) continue;
      nearest = std::abs(d.x());
      const Mat3 R = math::RotationFromEulerParameters(multibody::EulerParameters(q0, g));
      out[k].bogie = static_cast<int>(b);
      out[k].p_G = Vec3((R.transpose() * d).x(), 0.0, 0.0);
    }
  }
  return out;
}

Vec3 CalcPointAcceleration(const multibody::State& state, const VecX& vdot, int body, const Vec3& p_BP) {
  const multibody::BodyIndex b{body};
  const Mat3 R = BodyRotation(state, body);
  const Vec3 w = multibody::AngularVelocity(state.v, b);
  const Vec3 wdot = multibody::Angular(vdot, b);
  return multibody::Linear(vdot, b) + R * (wdot.cross(p_BP) + w.cross(w.cross(p_BP)));
}

void RunHistory::Reserve(Eigen::Index capacity, int num_wheelsets, int num_bogies, bool carbody) {
  size = 0;
  has_carbody = carbody;
  t_s.resize(capacity);
  s_m.resize(capacity, num_wheelsets);
  y_n.resize(capacity, 2 * num_wheelsets);
  q_n.resize(capacity, 2 * num_wheelsets);
  floor_m_s2.resize(capacity, carbody ? 3 * kFloorPoints : 0);
  bogie_m_s2.resize(capacity, 2 * num_bogies);
  bogie_over_axle_m_s2.resize(capacity, num_bogies > 0 ? num_wheelsets : 0);
  lateral_m.resize(capacity, num_wheelsets);
  yaw_rad.resize(capacity, num_wheelsets);
  contact_angle_rad.resize(capacity, 2 * num_wheelsets);
}

RunHistoryRecorder::RunHistoryRecorder(const CoupledModel& model, const RunParameters& parameters)
    : model_(model), axle_bogies_(BogieFramesOverWheelsets(model)) {
  // One frame every output_every exchange steps (flexible) or output steps (rigid), plus t = 0.
  const double frame_dt = model.run.track_time_step * std::max(1, model.run.output_every);
  const auto capacity = static_cast<Eigen::Index>(std::ceil(parameters.duration / frame_dt)) + 2;
  history_.Reserve(capacity, static_cast<int>(model.wheelsets.size()), static_cast<int>(model.bogie_frames.size()),
                   model.carbody >= 0);
  if (model.carbody >= 0) {
    // The floor's height above the car body's origin at assembly (z = 0 is the top of rail).
    const double z_c = multibody::Position(model.vehicle_initial.q, multibody::BodyIndex{model.carbody}).z();
    floor_points_ = CarbodyMeasuringPoints(model, model.run.vehicle.floor_height - z_c);
  }
}

void RunHistoryRecorder::SaveState(const std::string& prefix, StateArchive* a) const {
  const RunHistory& h = history_;
  a->PutInteger(prefix + "size", h.size);
  a->PutDoubles(prefix + "t_s", h.t_s.data(), static_cast<size_t>(h.size));
  a->PutMatrixRows(prefix + "s_m", h.s_m, h.size);
  a->PutMatrixRows(prefix + "y_n", h.y_n, h.size);
  a->PutMatrixRows(prefix + "q_n", h.q_n, h.size);
  a->PutMatrixRows(prefix + "floor_m_s2", h.floor_m_s2, h.size);
  a->PutMatrixRows(prefix + "bogie_m_s2", h.bogie_m_s2, h.size);
  a->PutMatrixRows(prefix + "lateral_m", h.lateral_m, h.size);
  a->PutMatrixRows(prefix + "yaw_rad", h.yaw_rad, h.size);
  a->PutMatrixRows(prefix + "contact_angle_rad", h.contact_angle_rad, h.size);
  a->PutMatrixRows(prefix + "bogie_over_axle_m_s2", h.bogie_over_axle_m_s2, h.size);
}

void RunHistoryRecorder::RestoreState(const std::string& prefix, const StateArchive& a) {
  RunHistory& h = history_;
  const Eigen::Index size = a.Integer(prefix + "size");
  if (size > h.capacity()) Grow(&h, size);
  const std::vector<double>& t = a.Doubles(prefix + "t_s");
  FERRO_THROW_UNLESS(static_cast<Eigen::Index>(t.size()) == size,
                     "checkpoint: the run history's times and rows differ");
  for (Eigen::Index i = 0; i < size; ++i) h.t_s[i] = t[static_cast<size_t>(i)];
  const std::array<std::pair<const char*, MatX*>, 5> columns = {{{"s_m", &h.s_m},
                                                                 {"y_n", &h.y_n},
                                                                 {"q_n", &h.q_n},
                                                                 {"floor_m_s2", &h.floor_m_s2},
                                                                 {"bogie_m_s2", &h.bogie_m_s2}}};
  for (const auto& [key, m] : columns) {
    const Eigen::Index rows = a.GetMatrixRows(prefix + key, m);
    FERRO_THROW_UNLESS(rows == size,
                       fmt::format("checkpoint: the run history's '{}' has {} rows, expected {}", key, rows, size));
  }
  // The curving and ÿ+-over-axle histories; a checkpoint written before they were recorded has
  // none: NaN rows, which the curving table skips (it starts where the resumed run does) and
  // which leave the simplified instability criterion unevaluated.
  const std::array<std::pair<const char*, MatX*>, 4> curving = {{{"lateral_m", &h.lateral_m},
                                                                 {"yaw_rad", &h.yaw_rad},
                                                                 {"contact_angle_rad", &h.contact_angle_rad},
                                                                 {"bogie_over_axle_m_s2", &h.bogie_over_axle_m_s2}}};
  for (const auto& [key, m] : curving) {
    if (!a.Has(prefix + key)) {
      m->topRows(size).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const Eigen::Index rows = a.GetMatrixRows(prefix + key, m);
    FERRO_THROW_UNLESS(rows == size,
                       fmt::format("checkpoint: the run history's '{}' has {} rows, expected {}", key, rows, size));
  }
  h.size = size;
}

bool RunHistoryRecorder::OnFrame(const RunFrame& f) {
  RunHistory& h = history_;
  if (h.size == h.capacity()) Grow(&h, 2 * std::max<Eigen::Index>(h.capacity(), 8));
  const Eigen::Index row = h.size;
  h.t_s[row] = f.t;
  const int nw = f.num_wheelsets;
  for (int k = 0; k < nw && k < h.s_m.cols(); ++k) {
    const WheelsetOutput& ws = (*f.wheelsets)[static_cast<size_t>(k)];
    h.s_m(row, k) = ws.s;
    h.lateral_m(row, k) = ws.y;
    h.yaw_rad(row, k) = ws.yaw;
    for (int side = 0; side < 2; ++side) {
      const WheelOutput& w = (*f.wheels)[static_cast<size_t>(2 * k + side)];
      h.y_n(row, 2 * k + side) = w.Y;
      h.q_n(row, 2 * k + side) = w.Q;
      h.contact_angle_rad(row, 2 * k + side) = w.n_contacts > 0 ? w.contact_angle : 0.0;
    }
  }
  const bool kinematics = f.vehicle != nullptr && f.vehicle->workspace != nullptr;
  const Vec3& g_W = model_.vehicle.gravity_W;
  if (h.has_carbody) {
    for (int i = 0; i < kFloorPoints; ++i) {
      Vec3 f_V = Vec3::Zero();
      if (kinematics) {
        const multibody::State& st = *f.vehicle->state;
        const Vec3 a_W = CalcPointAcceleration(st, f.vehicle->workspace->vdot, model_.carbody, floor_points_[i]);
        f_V = BodyRotation(st, model_.carbody).transpose() * (a_W - g_W);
      }
      h.floor_m_s2.block<1, 3>(row, 3 * i) = f_V.transpose();
    }
  }
  for (size_t b = 0; b < model_.bogie_frames.size(); ++b) {
    Vec3 f_G = Vec3::Zero();
    if (kinematics) {
      const multibody::State& st = *f.vehicle->state;
      const int body = model_.bogie_frames[b];
      const Vec3 a_W = CalcPointAcceleration(st, f.vehicle->workspace->vdot, body, Vec3::Zero());
      f_G = BodyRotation(st, body).transpose() * (a_W - g_W);
    }
    h.bogie_m_s2(row, static_cast<Eigen::Index>(2 * b)) = f_G.y();
    h.bogie_m_s2(row, static_cast<Eigen::Index>(2 * b + 1)) = f_G.z();
  }
  for (Eigen::Index k = 0; k < h.bogie_over_axle_m_s2.cols(); ++k) {
    const AxleBogieFrame& ab = axle_bogies_[static_cast<size_t>(k)];
    double lateral = 0.0;
    if (kinematics && ab.bogie >= 0) {
      const multibody::State& st = *f.vehicle->state;
      const int body = model_.bogie_frames[static_cast<size_t>(ab.bogie)];
      const Vec3 a_W = CalcPointAcceleration(st, f.vehicle->workspace->vdot, body, ab.p_G);
      lateral = BodyRotation(st, body).col(1).dot(a_W - g_W);
    }
    h.bogie_over_axle_m_s2(row, k) = lateral;
  }
  ++h.size;
  return true;
}

RunAssessmentInput MakeRunAssessmentInput(const CoupledModel& model, const RunParameters& parameters,
                                          const std::vector<double>& static_wheel_loads) {
  RunAssessmentInput in;
  in.sampling_rate_hz = 1.0 / (model.run.track_time_step * std::max(1, model.run.output_every));
  in.speed_m_s = parameters.speed;
  in.skip_time_s = parameters.skip_time;
  in.static_wheel_loads = static_wheel_loads;
  for (int b : model.bogie_frames) in.bogie_masses.push_back(model.vehicle.bodies[static_cast<size_t>(b)].mass);
  for (const AxleBogieFrame& ab : BogieFramesOverWheelsets(model)) in.axle_bogie.push_back(ab.bogie);
  // The smallest radius over the track the wheelsets run on in the section, sampled every metre.
  double s_min = 1e300, s_max = -1e300;
  for (int b : model.wheelsets) {
    const double s0 = model.run.start_s + multibody::Position(model.vehicle_initial.q, multibody::BodyIndex(b)).x();
    s_min = std::min(s_min, s0 + parameters.speed * parameters.skip_time);
    s_max = std::max(s_max, s0 + parameters.speed * parameters.duration);
  }
  double kappa = 0.0;
  constexpr double kStepM = 1.0;
  if (model.reference && s_max > s_min) {
    const TrackReference& ref = *model.reference;
    for (double s = std::max(s_min, ref.s_begin() + kStepM); s <= std::min(s_max, ref.s_end() - kStepM); s += kStepM)
      kappa = std::max(kappa, AbsCurvature(ref, s, 0.5 * kStepM));
  }
  // Below 1e-6 1/m (R > 1000 km) the heading difference is rounding: straight track.
  in.min_curve_radius_m = kappa > 1e-6 ? 1.0 / kappa : std::numeric_limits<double>::infinity();
  for (const auto& body : model.vehicle.bodies) in.vehicle_mass_kg += body.mass;
  if (kappa > 1e-6) {
    // The arc: the metres around the sharpest point of all the run travels (from t = 0) where |κ|
    // stays within 1 % of it, κ from the heading change over 10 m (the rails are tables sampled
    // every metre or two, whose interpolation ripples |κ| by more than 1 % over one sample on a
    // large radius). The arc's ends are then found to within about 5 m.
    constexpr double kBaseM = 5.0;
    const TrackReference& ref = *model.reference;
    double s_lo = 1e300, s_hi = -1e300;
    for (int b : model.wheelsets) {
      const double s0 = model.run.start_s + multibody::Position(model.vehicle_initial.q, multibody::BodyIndex(b)).x();
      s_lo = std::min(s_lo, s0);
      s_hi = std::max(s_hi, s0 + parameters.speed * parameters.duration);
    }
    s_lo = std::max(s_lo, ref.s_begin() + kBaseM);
    s_hi = std::min(s_hi, ref.s_end() - kBaseM);
    double s_peak = s_lo, k_peak = 0.0;
    for (double s = s_lo; s <= s_hi; s += kStepM) {
      const double k = AbsCurvature(ref, s, kBaseM);
      if (k > k_peak) k_peak = k, s_peak = s;
    }
    const auto on_arc = [&](double s) { return AbsCurvature(ref, s, kBaseM) >= 0.99 * k_peak; };
    // The arc's ends, beyond the stretch travelled if it goes on.
    double a = s_peak, b = s_peak;
    while (a - kStepM >= ref.s_begin() + kBaseM && on_arc(a - kStepM)) a -= kStepM;
    while (b + kStepM <= ref.s_end() - kBaseM && on_arc(b + kStepM)) b += kStepM;
    const double s_mid = 0.5 * (a + b);
    const Eigen::Isometry3d X_WT = ref.FrameAt(s_mid);
    const Mat3& R_WT = X_WT.linear();
    const Vec3 dt_ds =
        (ref.FrameAt(s_mid + 0.5 * kStepM).linear().col(0) - ref.FrameAt(s_mid - 0.5 * kStepM).linear().col(0)) /
        kStepM;
    in.has_arc = true;
    in.arc_s_begin_m = a;
    in.arc_s_end_m = b;
    in.arc_radius_m = 1.0 / k_peak;
    in.arc_cant_angle_rad = std::asin(std::clamp(R_WT.col(1).z(), -1.0, 1.0));
    in.arc_curvature_T = R_WT.transpose() * dt_ds;
    in.arc_gravity_T = R_WT.transpose() * model.vehicle.gravity_W;
  }
  return in;
}

namespace {

/* The curving table of the run's constant-radius part (the file comment of run_assessment.h). */
CurvingAssessment AssessCurving(const RunHistory& h, const RunAssessmentInput& in, Eigen::Index first,
                                const RunAssessmentOptions& o) {
  namespace a = assessment;
  constexpr double kFlangeContactAngle = std::numbers::pi / 4.0;  // 45°
  CurvingAssessment c;
  if (!in.has_arc) {
    c.note = "straight track: no curve to assess";
    return c;
  }
  c.radius_m = in.arc_radius_m;
  c.cant_angle_rad = in.arc_cant_angle_rad;
  c.arc_s_begin_m = in.arc_s_begin_m;
  c.arc_s_end_m = in.arc_s_end_m;
  const Eigen::Index n_axles = h.s_m.cols(), n_wheels = h.y_n.cols();
  // The frames after skip_time with every wheelset on the arc: one run of frames (the vehicle
  // enters and leaves the arc once).
  Eigen::Index lo = -1, hi = -1;
  for (Eigen::Index row = first; row < h.size; ++row) {
    bool on = std::isfinite(h.lateral_m(row, 0));
    for (Eigen::Index k = 0; k < n_axles && on; ++k)
      on = h.s_m(row, k) >= in.arc_s_begin_m && h.s_m(row, k) <= in.arc_s_end_m;
    if (on) {
      if (lo < 0) lo = row;
      hi = row;
    } else if (lo >= 0) {
      break;
    }
  }
  const double length = lo >= 0 && hi > lo ? h.s_m(hi, 0) - h.s_m(lo, 0) : 0.0;
  if (length < o.en14363.sliding.window_m) {
    c.note = fmt::format(
        "the vehicle is on the arc (s {:.0f}–{:.0f} m, R = {:.0f} m) for {:.1f} m after skip_time; "
        "the curving table needs {} m (a longer run, or a start nearer the arc)",
        in.arc_s_begin_m, in.arc_s_end_m, in.arc_radius_m, length, o.en14363.sliding.window_m);
    return c;
  }
  c.evaluated = true;
  c.t_start_s = h.t_s[lo];
  c.t_end_s = h.t_s[hi];
  c.length_m = length;
  c.speed_m_s = length / (c.t_end_s - c.t_start_s);
  const Eigen::Index n = hi - lo + 1;
  const double fs = in.sampling_rate_hz;
  const auto median = [](const VecX& x) { return a::CalcSectionStatistics(x).median; };
  // The 20 Hz filter runs over the whole section from skip_time (its start-up transient stays
  // outside the arc), then the arc's frames are taken.
  const auto filtered_on_arc = [&](const VecX& x) {
    const VecX f = a::LowPassForce(fs, x.segment(first, h.size - first), o.en14363);
    return VecX(f.segment(lo - first, n));
  };
  for (Eigen::Index k = 0; k < n_axles; ++k) {
    c.lateral_m.push_back(median(h.lateral_m.col(k).segment(lo, n)));
    c.yaw_rad.push_back(median(h.yaw_rad.col(k).segment(lo, n)));
    c.sum_y_qst_n.push_back(median(filtered_on_arc(h.y_n.col(2 * k) + h.y_n.col(2 * k + 1))));
  }
  for (Eigen::Index w = 0; w < n_wheels; ++w) {
    c.y_qst_n.push_back(median(filtered_on_arc(h.y_n.col(w))));
    c.q_qst_n.push_back(median(filtered_on_arc(h.q_n.col(w))));
    const VecX angle = h.contact_angle_rad.col(w).segment(lo, n);
    c.contact_angle_rad.push_back(median(angle));
    c.flange_share.push_back(static_cast<double>((angle.array() >= kFlangeContactAngle).count()) /
                             static_cast<double>(n));
    c.sum_y_n += c.y_qst_n.back();
    c.sum_q_n += c.q_qst_n.back();
  }
  const Vec3 F_T = in.vehicle_mass_kg * (c.speed_m_s * c.speed_m_s * in.arc_curvature_T - in.arc_gravity_T);
  c.balance_sum_y_n = -F_T.y();
  c.balance_sum_q_n = F_T.z();
  return c;
}

}  // namespace

RunAssessment AssessRun(const RunHistory& h, const RunAssessmentInput& in, const RunAssessmentOptions& o) {
  namespace a = assessment;
  const Eigen::Index n_wheels = h.y_n.cols();
  const Eigen::Index n_axles = h.s_m.cols();
  const Eigen::Index n_bogies = h.bogie_m_s2.cols() / 2;
  FERRO_THROW_UNLESS(in.speed_m_s > 0.0, fmt::format("expected a speed > 0 m/s, got {}", in.speed_m_s));
  FERRO_THROW_UNLESS(
      static_cast<Eigen::Index>(in.static_wheel_loads.size()) == n_wheels,
      fmt::format("expected {} static wheel loads (one per wheel), got {}", n_wheels, in.static_wheel_loads.size()));
  RunAssessment r;
  r.curve_radius_m = in.min_curve_radius_m;
  // 1. The section: the frames at or after skip_time.
  Eigen::Index first = 0;
  while (first < h.size && h.t_s[first] < in.skip_time_s - 1e-12) ++first;
  const Eigen::Index n = h.size - first;
  if (n < 2) {
    r.notes.push_back(fmt::format("no section to assess: {} frames after skip_time = {} s", n, in.skip_time_s));
    return r;
  }
  const auto seg = [&](const auto& column) { return column.segment(first, n); };
  r.section_t_start_s = h.t_s[first];
  r.section_t_end_s = h.t_s[h.size - 1];
  r.section_length_m = in.speed_m_s * (r.section_t_end_s - r.section_t_start_s);
  const double fs = in.sampling_rate_hz;
  const VecX travelled = in.speed_m_s * seg(h.t_s);  // s_k(t) − s_k(0), the same for every wheelset

  // 2. EN 14363 forces: per wheel (Y/Q)_2m and the quasi-static values, per axle (ΣY)_2m.
  if (r.section_length_m >= o.en14363.sliding.window_m) {
    r.evaluated = true;
    VecX mean, q_filtered;
    for (Eigen::Index w = 0; w < n_wheels; ++w) {
      WheelRunAssessment wr;
      const double q0 = in.static_wheel_loads[static_cast<size_t>(w)];
      wr.forces = a::AssessWheel(fs, travelled, seg(h.y_n.col(w)), seg(h.q_n.col(w)), in.min_curve_radius_m, o.en14363,
                                 &mean, &q_filtered);
      if (r.y_over_q_2m.size() == 0) r.y_over_q_2m.resize(mean.size(), n_wheels);
      r.y_over_q_2m.col(w) = mean;
      wr.limits = a::TrackLoadingLimits(q0, in.speed_m_s);
      const VecX unloading = (q_filtered.array() - q0) / q0;
      wr.max_unloading = -a::CalcSectionStatistics(unloading, o.en14363.percentiles).p_low;
      wr.q_max_pass = wr.forces.q_max_n <= wr.limits.q_max_n;
      wr.y_qst_pass = std::abs(wr.forces.y_qst_n) <= wr.limits.y_qst_n;
      wr.q_qst_pass = wr.forces.q_qst_n <= wr.limits.q_qst_n;
      wr.unloading_pass = wr.max_unloading <= o.unloading_limit;
      r.all_pass =
          r.all_pass && wr.forces.y_over_q_pass && wr.q_max_pass && wr.y_qst_pass && wr.q_qst_pass && wr.unloading_pass;
      // The unfiltered load's rate of change between frames (the chatter indicator): its r.m.s.
      // over consecutive windows of kChatterWindow, the largest of them; a remainder shorter
      // than a window is covered by the window that ends with the section (the whole section
      // when it is shorter than one window).
      const VecX rate = (seg(h.q_n.col(w)).tail(n - 1) - seg(h.q_n.col(w)).head(n - 1)) * fs;
      const Eigen::Index per_window =
          std::min(rate.size(), std::max<Eigen::Index>(2, std::llround(kChatterWindow * fs)));
      VecX block_rms(rate.size() / per_window);
      a::CalcBlockRms(rate, per_window, block_rms);
      wr.q_rate_rms = block_rms.maxCoeff();
      if (rate.size() % per_window != 0)
        wr.q_rate_rms =
            std::max(wr.q_rate_rms, rate.tail(per_window).norm() / std::sqrt(static_cast<double>(per_window)));
      wr.chatter = wr.q_rate_rms > kChatterRate * q0;
      r.wheels.push_back(wr);
    }
    for (Eigen::Index k = 0; k < n_axles; ++k) {
      const double p =
          in.static_wheel_loads[static_cast<size_t>(2 * k)] + in.static_wheel_loads[static_cast<size_t>(2 * k + 1)];
      const VecX sum_y = seg(h.y_n.col(2 * k)) + seg(h.y_n.col(2 * k + 1));
      const a::AxleAssessment ax = a::AssessAxle(fs, travelled, sum_y, p, o.track_shift_alpha, o.en14363, &mean);
      if (r.sum_y_2m_n.size() == 0) r.sum_y_2m_n.resize(mean.size(), n_axles);
      r.sum_y_2m_n.col(k) = mean;
      r.all_pass = r.all_pass && ax.sum_y_pass;
      r.axles.push_back(ax);
    }
    const Eigen::Index m = std::max(r.y_over_q_2m.rows(), r.sum_y_2m_n.rows());
    r.window_distance_m.resize(m);
    r.window_t_s.resize(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      r.window_distance_m[k] =
          travelled[0] + 0.5 * o.en14363.sliding.window_m + static_cast<double>(k) * o.en14363.sliding.step_m;
      r.window_t_s[k] = r.window_distance_m[k] / in.speed_m_s;
    }
  } else {
    r.notes.push_back(
        fmt::format("EN 14363 forces not assessed: the section is {:.2f} m, shorter than the {} m "
                    "sliding window",
                    r.section_length_m, o.en14363.sliding.window_m));
  }

  // 3. EN 14363 accelerations: car body over the bogies (ÿ*, z̈*), bogie frames (ÿ+, z̈+).
  r.accel_t_s = seg(h.t_s);
  if (h.has_carbody) {
    r.carbody_band_m_s2.resize(n, 4);
    const int over_bogie[2] = {0, 2};  // floor points front, rear
    for (int p = 0; p < 2; ++p) {
      std::array<a::AccelerationAssessment, 2> axes;
      const Eigen::Index col = 3 * over_bogie[p];
      axes[0] = a::AssessCarbodyAcceleration(fs, seg(h.floor_m_s2.col(col + 1)), o.ride_limits.lateral_max,
                                             o.ride_limits.lateral_rms, o.en14363);
      axes[1] = a::AssessCarbodyAcceleration(fs, seg(h.floor_m_s2.col(col + 2)), o.ride_limits.vertical_max,
                                             o.ride_limits.vertical_rms, o.en14363);
      r.carbody_band_m_s2.col(p) = a::BandPassAcceleration(fs, seg(h.floor_m_s2.col(col + 1)), o.en14363);
      r.carbody_band_m_s2.col(2 + p) = a::BandPassAcceleration(fs, seg(h.floor_m_s2.col(col + 2)), o.en14363);
      r.all_pass = r.all_pass && axes[0].max_pass && axes[0].rms_pass && axes[1].max_pass && axes[1].rms_pass;
      r.carbody.push_back(axes);
    }
  }
  for (Eigen::Index b = 0; b < n_bogies; ++b) {
    std::array<a::AccelerationAssessment, 2> axes;
    constexpr double kNoLimit = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 2; ++j)
      axes[j] = a::AssessCarbodyAcceleration(fs, seg(h.bogie_m_s2.col(2 * b + j)), kNoLimit, kNoLimit, o.en14363);
    r.bogies.push_back(axes);
  }

  // 3a. The instability criterion (normal method: ΣY per axle; simplified: ÿ+ over each axle).
  if (r.section_length_m >= o.en14363.stability.sliding.window_m) {
    for (Eigen::Index k = 0; k < n_axles; ++k) {
      const double p =
          in.static_wheel_loads[static_cast<size_t>(2 * k)] + in.static_wheel_loads[static_cast<size_t>(2 * k + 1)];
      const VecX sum_y = seg(h.y_n.col(2 * k)) + seg(h.y_n.col(2 * k + 1));
      r.axle_stability.push_back(a::AssessStability(
          fs, travelled, sum_y, a::TrackShiftForceRmsLimit(p, o.track_shift_alpha), o.en14363.stability));
      a::StabilityAssessment frame;
      const int b = k < static_cast<Eigen::Index>(in.axle_bogie.size()) ? in.axle_bogie[static_cast<size_t>(k)] : -1;
      const double mass = b >= 0 ? in.bogie_masses.at(static_cast<size_t>(b)) : 0.0;
      if (b >= 0 && mass >= a::kBogieMassWithoutYPlusLimitKg) {
        r.notes.push_back(
            fmt::format("EN 14363 simplified stability not assessed over axle {}: its bogie frame's mass "
                        "{:.0f} kg leaves no ÿ+ limit (12 − m+/5 ≤ 0)",
                        k, mass));
      } else if (b >= 0 && k < h.bogie_over_axle_m_s2.cols() && seg(h.bogie_over_axle_m_s2.col(k)).allFinite()) {
        frame = a::AssessStability(fs, travelled, seg(h.bogie_over_axle_m_s2.col(k)),
                                   a::BogieFrameAccelerationRmsLimit(mass), o.en14363.stability);
      }
      r.bogie_stability.push_back(frame);
      r.all_pass = r.all_pass && r.axle_stability.back().pass && frame.pass;
    }
  } else {
    r.notes.push_back(
        fmt::format("EN 14363 stability not assessed: the section is {:.1f} m, shorter than the {} m "
                    "sliding r.m.s. window",
                    r.section_length_m, o.en14363.stability.sliding.window_m));
  }

  // 4. EN 12299 at the floor points: the same evaluation as `ferro comfort`.
  if (h.has_carbody) {
    r.comfort_duration_s = static_cast<double>(n) / fs;
    const auto block = static_cast<Eigen::Index>(std::llround(o.comfort.block_s * fs));
    if (n >= block && fs >= a::kMinComfortSamplingRateHz) {
      for (int i = 0; i < kFloorPoints; ++i)
        r.comfort.push_back(a::EvaluateRideComfort(fs, r.section_t_start_s, seg(h.floor_m_s2.col(3 * i)),
                                                   seg(h.floor_m_s2.col(3 * i + 1)), seg(h.floor_m_s2.col(3 * i + 2)),
                                                   o.comfort));
      r.comfort_short = r.comfort.front().partial;
      if (r.comfort_short)
        r.notes.push_back(
            fmt::format("EN 12299: the section is {:.1f} s; N_MV needs a 5 min record, so it is from a "
                        "partial period of {} blocks of {} s (an indication, not an EN 12299 value)",
                        r.comfort_duration_s, r.comfort.front().num_blocks, o.comfort.block_s));
    } else {
      r.notes.push_back(
          fmt::format("EN 12299 not evaluated: the section is {:.2f} s at {:.0f} Hz; it needs one {} s "
                      "block at {} Hz or more",
                      r.comfort_duration_s, fs, o.comfort.block_s, a::kMinComfortSamplingRateHz));
    }
  }
  r.curving = AssessCurving(h, in, first, o);
  return r;
}

}  // namespace ferro::cosim
