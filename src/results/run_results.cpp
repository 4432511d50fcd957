#include "results/run_results.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "cosim/hunting_analysis.h"
#include "results/assessment_results.h"
#include "results/result_files.h"
#include "math/rotation.h"
#include "multibody/state_layout.h"

namespace ferro::results {

namespace fs = std::filesystem;

namespace {

constexpr int kFiles = 5;
constexpr const char* kFileNames[kFiles] = {"wheelsets.csv", "wheels.csv", "axles.csv", "carbody.csv", "rails.csv"};

double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

const char* kSides[2] = {"left", "right"};

}  // namespace

RunResultWriter::RunResultWriter(const cosim::CoupledModel& model, const cosim::RunParameters& parameters,
                                 const std::string& dir, const std::string& label, bool progress, ResultFileMode mode)
    : model_(model),
      parameters_(parameters),
      dir_(dir),
      label_(label),
      flexible_(label == "flexible"),
      progress_(progress),
      history_(model, parameters) {
  fs::create_directories(dir);
  const auto& names = model.run.vehicle.wheelsets;
  const size_t nw = model.wheelsets.size();
  y_.assign(nw, {});
  wheel_max_.assign(2 * nw, {});
  track_load_max_.assign(2 * nw, {});
  axle_max_.assign(nw, {});
  std::FILE** files[kFiles] = {&wheelsets_, &wheels_, &axles_, &carbody_, &rails_};
  for (int i = 0; i < kFiles; ++i) *files[i] = OpenResultFile(dir + "/" + kFileNames[i], mode);
  // Carbody points above the bogie centres (the mean of each bogie's wheelsets at t = 0), at the
  // height of the car body's origin.
  const std::array<Vec3, cosim::kFloorPoints> points = cosim::CarbodyMeasuringPoints(model, 0.0);
  for (int i = 0; i < cosim::kFloorPoints; ++i) carbody_points_[i] = points[static_cast<size_t>(i)];
  vehicle_writer_ =
      std::make_unique<MbsResultWriter>(model.vehicle, dir + "/vehicle", parameters.vtk_every > 0 ? 1 : 0, mode);
  wall_start_ = Now();
  if (mode == ResultFileMode::kAppend) return;  // the headers are there
  std::fprintf(wheelsets_, "t,s");
  std::fprintf(wheels_, "t");
  std::fprintf(axles_, "t");
  std::fprintf(rails_, "t");
  for (size_t k = 0; k < nw; ++k) {
    const std::string& w = k < names.size() ? names[k] : fmt::format("ws{}", k);
    std::fprintf(wheelsets_, ",%s.y,%s.yaw,%s.z,%s.roll", w.c_str(), w.c_str(), w.c_str(), w.c_str());
    std::fprintf(axles_, ",%s.sumY", w.c_str());
    for (const char* s : kSides) {
      for (const char* q : {"Y", "Q", "Y_Q", "dQ_Q", "Tgamma", "n", "contact_y", "contact_angle", "penetration"})
        std::fprintf(wheels_, ",%s.%s.%s", w.c_str(), s, q);
      for (const char* q : {"uy", "uz", "rx"}) std::fprintf(rails_, ",%s.%s.%s", w.c_str(), s, q);
      if (flexible_)
        for (const char* q : {"pad_Fy", "pad_Fz", "sleeper_Fz"}) std::fprintf(rails_, ",%s.%s.%s", w.c_str(), s, q);
    }
  }
  std::fprintf(wheelsets_, "\n");
  std::fprintf(wheels_, "\n");
  std::fprintf(axles_, "\n");
  std::fprintf(rails_, "\n");
  std::fprintf(carbody_, "t,ay_front,ay_centre,ay_rear,az_front,az_centre,az_rear\n");
}

RunResultWriter::~RunResultWriter() {
  for (std::FILE* f : {wheelsets_, wheels_, axles_, carbody_, rails_})
    if (f != nullptr) std::fclose(f);
}

void RunResultWriter::SaveState(const std::string& prefix, StateArchive* a) const {
  std::FILE* const files[kFiles] = {wheelsets_, wheels_, axles_, carbody_, rails_};
  for (int i = 0; i < kFiles; ++i) a->PutInteger(prefix + "size." + kFileNames[i], ResultFileSize(files[i]));
  a->PutDoubleList(prefix + "t", t_);
  for (size_t k = 0; k < y_.size(); ++k) a->PutDoubleList(prefix + fmt::format("y.{}", k), y_[k]);
  const double maxima[7] = {max_y_q_, max_sum_y_, max_dq_q_, min_dq_q_, max_ay_, max_az_, t_max_y_q_};
  a->PutDoubles(prefix + "maxima", maxima, 7);
  std::vector<double> wheels, axles;
  for (const WheelMaxima& m : wheel_max_)
    wheels.insert(wheels.end(), {m.q0, m.max_q, m.max_abs_y, m.max_tgamma, m.max_y_q, m.t_max_y_q, m.max_unloading,
                                 m.t_max_unloading});
  for (const AxleMaxima& m : axle_max_) axles.insert(axles.end(), {m.max_abs_sum_y, m.t_max_abs_sum_y});
  a->PutDoubleList(prefix + "wheel_maxima", wheels);
  std::vector<double> track_loads;
  for (const TrackLoadMaxima& m : track_load_max_)
    track_loads.insert(track_loads.end(),
                       {m.max_deflection, m.max_pad_vertical, m.max_abs_pad_lateral, m.max_foundation});
  a->PutDoubleList(prefix + "track_load_maxima", track_loads);
  a->PutDoubleList(prefix + "axle_maxima", axles);
  a->PutInteger(prefix + "counted_frames", counted_frames_);
  a->PutInteger(prefix + "frames", frames_);
  history_.SaveState(prefix + "history.", a);
  vehicle_writer_->SaveState(prefix + "vehicle.", a);
  a->PutDoubleList(prefix + "track_vtk_times", track_vtk_ ? track_vtk_->times() : std::vector<double>{});
}

void RunResultWriter::RestoreState(const std::string& prefix, const StateArchive& a) {
  std::FILE* const files[kFiles] = {wheelsets_, wheels_, axles_, carbody_, rails_};
  for (int i = 0; i < kFiles; ++i)
    CutResultFile(files[i], a.Integer(prefix + "size." + kFileNames[i]), dir_ + "/" + kFileNames[i]);
  t_ = a.DoubleList(prefix + "t");
  for (size_t k = 0; k < y_.size(); ++k) y_[k] = a.DoubleList(prefix + fmt::format("y.{}", k));
  const std::vector<double> maxima = a.DoubleList(prefix + "maxima");
  FERRO_THROW_UNLESS(maxima.size() == 7, "checkpoint: the run's maxima have another size");
  max_y_q_ = maxima[0];
  max_sum_y_ = maxima[1];
  max_dq_q_ = maxima[2];
  min_dq_q_ = maxima[3];
  max_ay_ = maxima[4];
  max_az_ = maxima[5];
  t_max_y_q_ = maxima[6];
  const std::vector<double> wheels = a.DoubleList(prefix + "wheel_maxima");
  const std::vector<double> axles = a.DoubleList(prefix + "axle_maxima");
  FERRO_THROW_UNLESS(wheels.size() == 8 * wheel_max_.size() && axles.size() == 2 * axle_max_.size(),
                     "checkpoint: written for another number of wheelsets");
  for (size_t w = 0; w < wheel_max_.size(); ++w) {
    const double* v = &wheels[8 * w];
    wheel_max_[w] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
  }
  for (size_t k = 0; k < axle_max_.size(); ++k) axle_max_[k] = {axles[2 * k], axles[2 * k + 1]};
  // The track loads' maxima; a checkpoint written before they were recorded has none: they then
  // cover the resumed part only, and summary.json says so.
  track_load_partial_ = !a.Has(prefix + "track_load_maxima");
  if (!track_load_partial_) {
    const std::vector<double> loads = a.DoubleList(prefix + "track_load_maxima");
    FERRO_THROW_UNLESS(loads.size() == 4 * track_load_max_.size(), "checkpoint: written for another number of wheels");
    for (size_t w = 0; w < track_load_max_.size(); ++w)
      track_load_max_[w] = {loads[4 * w], loads[4 * w + 1], loads[4 * w + 2], loads[4 * w + 3]};
  }
  counted_frames_ = a.Integer(prefix + "counted_frames");
  frames_ = a.Integer(prefix + "frames");
  history_.RestoreState(prefix + "history.", a);
  vehicle_writer_->RestoreState(prefix + "vehicle.", a);
  // The track's VTK writer is made at the next VTK frame (it needs the frame's track model).
  track_vtk_times_ = a.DoubleList(prefix + "track_vtk_times");
  progress_start_fraction_ = t_.empty() ? 0.0 : std::clamp(t_.back() / parameters_.duration, 0.0, 1.0);
}

bool RunResultWriter::OnFrame(const cosim::RunFrame& f) {
  const int nw = f.num_wheelsets;
  const auto& ws = *f.wheelsets;
  const auto& wh = *f.wheels;
  std::fprintf(wheelsets_, "%.6f,%.6f", f.t, nw > 0 ? ws[0].s : 0.0);
  std::fprintf(wheels_, "%.6f", f.t);
  std::fprintf(axles_, "%.6f", f.t);
  std::fprintf(rails_, "%.6f", f.t);
  t_.push_back(f.t);
  const bool counted = f.t >= parameters_.skip_time - 1e-12;
  if (counted) ++counted_frames_;
  for (int k = 0; k < nw; ++k) {
    const cosim::WheelsetOutput& o = ws[static_cast<size_t>(k)];
    std::fprintf(wheelsets_, ",%.9e,%.9e,%.9e,%.9e", o.y, o.yaw, o.z, o.roll);
    y_[static_cast<size_t>(k)].push_back(o.y);
    double sum_y = 0.0;
    for (int side = 0; side < 2; ++side) {
      const cosim::WheelOutput& w = wh[static_cast<size_t>(2 * k + side)];
      std::fprintf(wheels_, ",%.6e,%.6e,%.6e,%.6e,%.6e,%d,%.6e,%.6e,%.6e", w.Y, w.Q, w.Y_Q, w.dQ_Q, w.Tgamma,
                   w.n_contacts, w.contact_y, w.contact_angle, w.penetration);
      const cosim::RailKinematics& r = f.coupling->rail(2 * k + side);
      std::fprintf(rails_, ",%.6e,%.6e,%.6e", r.d_T.y(), r.d_T.z(), r.theta_T.x());
      const bool flexible = flexible_;
      const cosim::SleeperLoad& sleeper = f.coupling->sleeper_load(2 * k + side);
      if (flexible)
        std::fprintf(rails_, ",%.6e,%.6e,%.6e", sleeper.pad_lateral, sleeper.pad_vertical, sleeper.foundation);
      if (counted) {
        TrackLoadMaxima& tm = track_load_max_[static_cast<size_t>(2 * k + side)];
        tm.max_deflection = std::max(tm.max_deflection, -r.d_T.z());
        if (flexible) {
          tm.max_pad_vertical = std::max(tm.max_pad_vertical, sleeper.pad_vertical);
          tm.max_abs_pad_lateral = std::max(tm.max_abs_pad_lateral, std::abs(sleeper.pad_lateral));
          tm.max_foundation = std::max(tm.max_foundation, sleeper.foundation);
        }
      }
      sum_y += w.Y;
      WheelMaxima& wm = wheel_max_[static_cast<size_t>(2 * k + side)];
      // The static wheel load Q0 the vehicle was placed with (ΔQ/Q is relative to it).
      wm.q0 = f.coupling->static_wheel_load(2 * k + side);
      if (counted) {
        if (w.Y_Q > max_y_q_) {
          max_y_q_ = w.Y_Q;
          t_max_y_q_ = f.t;
        }
        max_dq_q_ = std::max(max_dq_q_, w.dQ_Q);
        min_dq_q_ = std::min(min_dq_q_, w.dQ_Q);
        const bool first = counted_frames_ == 1;
        wm.max_q = first ? w.Q : std::max(wm.max_q, w.Q);
        wm.max_abs_y = std::max(wm.max_abs_y, std::abs(w.Y));
        wm.max_tgamma = first ? w.Tgamma : std::max(wm.max_tgamma, w.Tgamma);
        if (first || w.Y_Q > wm.max_y_q) {
          wm.max_y_q = w.Y_Q;
          wm.t_max_y_q = f.t;
        }
        if (first || -w.dQ_Q > wm.max_unloading) {
          wm.max_unloading = -w.dQ_Q;
          wm.t_max_unloading = f.t;
        }
      }
    }
    std::fprintf(axles_, ",%.6e", sum_y);
    if (counted) {
      max_sum_y_ = std::max(max_sum_y_, std::abs(sum_y));
      AxleMaxima& am = axle_max_[static_cast<size_t>(k)];
      if (std::abs(sum_y) > am.max_abs_sum_y || counted_frames_ == 1) {
        am.max_abs_sum_y = std::abs(sum_y);
        am.t_max_abs_sum_y = f.t;
      }
    }
  }
  // Carbody accelerations at the floor above the bogie centres and at the centre, in T.
  double ay[3] = {0, 0, 0}, az[3] = {0, 0, 0};
  if (model_.carbody >= 0 && f.vehicle != nullptr && f.vehicle->workspace != nullptr) {
    const multibody::State& st = *f.vehicle->state;
    const VecX& vdot = f.vehicle->workspace->vdot;
    const Eigen::Isometry3d X_WT =
        model_.reference->FrameAt(nw > 0 ? 0.5 * (ws[0].s + ws[static_cast<size_t>(nw - 1)].s) : 0.0);
    for (int i = 0; i < 3; ++i) {
      const Vec3 a_W = cosim::CalcPointAcceleration(st, vdot, model_.carbody, carbody_points_[i]);
      ay[i] = a_W.dot(X_WT.linear().col(1));
      az[i] = a_W.dot(X_WT.linear().col(2));
      if (counted) {
        max_ay_ = std::max(max_ay_, std::abs(ay[i]));
        max_az_ = std::max(max_az_, std::abs(az[i]));
      }
    }
  }
  std::fprintf(carbody_, "%.6f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", f.t, ay[0], ay[1], ay[2], az[0], az[1], az[2]);
  for (std::FILE* file : {wheelsets_, wheels_, axles_, rails_}) std::fprintf(file, "\n");
  for (std::FILE* file : {wheelsets_, wheels_, axles_, carbody_, rails_}) std::fflush(file);
  // VTK (vehicle every vtk_every exchange steps; the multibody writer's own CSVs at every row).
  const bool vtk = parameters_.vtk_every > 0 && (f.step % parameters_.vtk_every == 0);
  if (f.vehicle != nullptr) vehicle_writer_->Write(*f.vehicle, vtk);
  if (vtk && f.track != nullptr) {
    if (!track_vtk_) {
      fs::create_directories(dir_ + "/track");
      track_vtk_ = std::make_unique<VtkSeriesWriter>(f.track->model(), dir_ + "/track",
                                                     model_.track_spec.constants.deformation_scale_factor);
      track_vtk_->ContinueAfter(track_vtk_times_);  // the frames before a checkpoint (none at the start)
    }
    track_vtk_->Write(f.t, f.track->state().u);
  }
  history_.OnFrame(f);
  ++frames_;
  if (progress_) {
    const double now = Now();
    if (now - last_progress_ > 0.5 || f.t >= parameters_.duration - 1e-9) {
      last_progress_ = now;
      const double frac = std::clamp(f.t / parameters_.duration, 0.0, 1.0);
      const double elapsed = now - wall_start_;
      // The rate since this process started (a resumed run started at its checkpoint).
      const double done = frac - progress_start_fraction_;
      const double eta = done > 1e-6 ? elapsed * (1.0 - frac) / done : 0.0;
      const int bar = static_cast<int>(30 * frac);
      std::fprintf(stderr, "\r  %-8s [%.*s%*s] %5.1f %%  t = %6.2f s  s = %7.1f m  y1 = %+6.2f mm  %5.0f s left ",
                   label_.c_str(), bar, "##############################", 30 - bar, "", 100.0 * frac, f.t,
                   nw > 0 ? ws[0].s : 0.0, nw > 0 ? 1e3 * ws[0].y : 0.0, eta);
      std::fflush(stderr);
    }
  }
  return true;
}

std::string RunResultWriter::Finish(const cosim::RunOutcome& outcome) {
  if (progress_) std::fprintf(stderr, "\n");
  using nlohmann::json;
  json j;
  j["track"] = label_;
  j["speed_kmh"] = 3.6 * parameters_.speed;
  j["skip_time"] = parameters_.skip_time;
  j["completed"] = outcome.completed;
  if (!outcome.completed) {
    j["failure"] = outcome.failure;
    // A model used outside its validity (cosim::ModelValidityError), not a numerical failure: the
    // motion after it says nothing about the vehicle.
    j["stopped_outside_validity"] = outcome.outside_validity;
  }
  j["t_end"] = outcome.t_end;
  j["exchange_steps"] = outcome.steps;
  j["track_iterations_per_step"] =
      outcome.steps > 0 ? static_cast<double>(outcome.track_iterations) / outcome.steps : 0.0;
  j["track_solves_per_step"] = outcome.steps > 0 ? static_cast<double>(outcome.track_solves) / outcome.steps : 0.0;
  j["vehicle_rhs_evaluations"] = outcome.vehicle_rhs;
  j["wall_seconds"] = outcome.wall_seconds;
  j["real_time_factor"] = outcome.t_end > 0 ? outcome.wall_seconds / outcome.t_end : 0.0;
  json w = json::object();
  const auto& names = model_.run.vehicle.wheelsets;
  const auto name_of = [&](size_t k) { return k < names.size() ? names[k] : fmt::format("ws{}", k); };
  bool all_decay = true;
  for (size_t k = 0; k < y_.size(); ++k) {
    cosim::HuntingAnalysisOptions o;
    o.skip_time = parameters_.skip_time;
    o.speed = parameters_.speed;
    json m;
    cosim::HuntingMetrics h;
    try {
      h = cosim::AnalyseHunting(t_, y_[k], o);
    } catch (const Error& e) {
      m["verdict"] = "not_analysed";
      m["verdict_basis"] = "not_analysed";
      m["verdict_decay_rate_per_s"] = nullptr;
      m["note"] = e.what();
      all_decay = false;
      w[name_of(k)] = m;
      continue;
    }
    m["verdict"] = cosim::ToString(h.verdict);
    // The rule that decided and the σ it used (null for the rules without σ): what to quote
    // next to the verdict. decay_rate_per_s (all extrema) is kept for the plots and scripts.
    m["verdict_basis"] = cosim::ToString(h.verdict_basis);
    m["verdict_decay_rate_per_s"] = h.verdict_decay_rate;
    m["envelope_rms_ratio"] = h.envelope_rms_ratio;
    if (!h.note.empty()) m["note"] = h.note;
    m["decay_rate_per_s"] = h.decay_rate;
    m["decay_rate_late_per_s"] = h.decay_rate_late;
    m["log_decrement"] = h.log_decrement;
    m["damping_ratio"] = h.damping_ratio;
    m["frequency_hz"] = h.frequency;
    m["wavelength_m"] = h.wavelength;
    m["amplitude_start_m"] = h.amplitude_start;
    m["amplitude_end_m"] = h.amplitude_end;
    m["max_abs_m"] = h.max_abs;
    m["rms_m"] = h.rms;
    m["peaks"] = static_cast<int>(h.peaks.size());
    // The quasi-static (curving) offset, and whether the verdict is of the oscillation about it.
    m["curving_offset_removed"] = h.curving_offset_removed;
    m["quasi_static_max_abs_m"] = h.quasi_static_max_abs;
    m["quasi_static_end_m"] = h.quasi_static_end;
    all_decay = all_decay &&
                (h.verdict == cosim::HuntingVerdict::kDecaying || h.verdict == cosim::HuntingVerdict::kTooSmallToTell);
    w[name_of(k)] = m;
  }
  j["wheelsets"] = w;
  j["hunting_decays"] = all_decay;
  j["max_Y_over_Q"] = max_y_q_;
  j["t_max_Y_over_Q"] = t_max_y_q_;
  j["max_abs_track_shift_force_N"] = max_sum_y_;
  j["max_wheel_unloading_dQ_over_Q"] = -min_dq_q_;
  j["max_wheel_overload_dQ_over_Q"] = max_dq_q_;
  j["max_abs_carbody_lateral_acceleration"] = max_ay_;
  j["max_abs_carbody_vertical_acceleration"] = max_az_;

  // Per wheel and per axle (maxima after skip_time; null when no frame reached it), and the
  // checks against the limits: EN 14363 Nadal Y/Q ≤ 0.8 and wheel unloading ΔQ/Q ≤ 0.6, and
  // Prud'homme |ΣY| ≤ 10 kN + P/3 with P the static axle load (α = 1).
  constexpr double kNadal = 0.8, kUnloading = 0.6;
  const bool any = counted_frames_ > 0;
  const auto value = [&](double v) { return any ? json(v) : json(nullptr); };
  json wheels = json::object(), axles = json::object(), prudhomme = json::object();
  std::string worst_y_q_wheel, worst_unloading_wheel, worst_axle;
  double worst_y_q = -1e300, worst_unloading = -1e300, worst_ratio = -1e300, t_y_q = 0.0, t_unloading = 0.0;
  double worst_sum_y = 0.0, worst_limit = 0.0, t_sum_y = 0.0;
  for (size_t k = 0; k < axle_max_.size(); ++k) {
    double p_axle = 0.0;
    for (int side = 0; side < 2; ++side) {
      const WheelMaxima& wm = wheel_max_[2 * k + static_cast<size_t>(side)];
      const std::string wname = fmt::format("{}.{}", name_of(k), kSides[side]);
      p_axle += wm.q0;
      wheels[wname] = {{"static_load_Q0_N", wm.q0},
                       {"max_Q_N", value(wm.max_q)},
                       {"max_abs_Y_N", value(wm.max_abs_y)},
                       {"max_Tgamma_N", value(wm.max_tgamma)},
                       {"max_Y_over_Q", value(wm.max_y_q)},
                       {"t_max_Y_over_Q", value(wm.t_max_y_q)},
                       {"max_unloading_dQ_over_Q", value(wm.max_unloading)},
                       {"t_max_unloading", value(wm.t_max_unloading)},
                       {"Y_over_Q_pass", any ? json(wm.max_y_q <= kNadal) : json(nullptr)},
                       {"unloading_pass", any ? json(wm.max_unloading <= kUnloading) : json(nullptr)}};
      if (wm.max_y_q > worst_y_q) {
        worst_y_q = wm.max_y_q;
        worst_y_q_wheel = wname;
        t_y_q = wm.t_max_y_q;
      }
      if (wm.max_unloading > worst_unloading) {
        worst_unloading = wm.max_unloading;
        worst_unloading_wheel = wname;
        t_unloading = wm.t_max_unloading;
      }
    }
    const AxleMaxima& am = axle_max_[k];
    const double limit = 10e3 + p_axle / 3.0;
    prudhomme[name_of(k)] = limit;
    axles[name_of(k)] = {{"static_axle_load_P_N", p_axle},
                         {"track_shift_force_limit_N", limit},
                         {"max_abs_track_shift_force_N", value(am.max_abs_sum_y)},
                         {"t_max_abs_track_shift_force", value(am.t_max_abs_sum_y)},
                         {"track_shift_force_over_limit", value(am.max_abs_sum_y / limit)},
                         {"track_shift_force_pass", any ? json(am.max_abs_sum_y <= limit) : json(nullptr)}};
    if (am.max_abs_sum_y / limit > worst_ratio) {
      worst_ratio = am.max_abs_sum_y / limit;
      worst_axle = name_of(k);
      worst_sum_y = am.max_abs_sum_y;
      worst_limit = limit;
      t_sum_y = am.t_max_abs_sum_y;
    }
  }
  j["wheels"] = wheels;
  j["axles"] = axles;
  // Track loading under each wheel (after skip_time): the rail's deflection, on the FE track the
  // rail-seat and foundation loads of the sleeper nearest to the wheel, and the dynamic factor.
  {
    const bool flexible = flexible_;
    const auto flex = [&](double v) { return any && flexible ? json(v) : json(nullptr); };
    json per_wheel = json::object();
    double worst_factor = 0.0, worst_pad = 0.0, worst_foundation = 0.0, worst_deflection = 0.0;
    for (size_t wheel = 0; wheel < track_load_max_.size(); ++wheel) {
      const TrackLoadMaxima& tm = track_load_max_[wheel];
      const WheelMaxima& wm = wheel_max_[wheel];
      const double factor = wm.q0 > 0.0 ? wm.max_q / wm.q0 : 0.0;
      per_wheel[fmt::format("{}.{}", name_of(wheel / 2), kSides[wheel % 2])] = {
          {"max_rail_deflection_m", flex(tm.max_deflection)},
          {"max_pad_vertical_N", flex(tm.max_pad_vertical)},
          {"max_abs_pad_lateral_N", flex(tm.max_abs_pad_lateral)},
          {"max_sleeper_foundation_N", flex(tm.max_foundation)},
          {"dynamic_factor_Qmax_over_Q0", value(factor)}};
      worst_factor = std::max(worst_factor, factor);
      worst_pad = std::max(worst_pad, tm.max_pad_vertical);
      worst_foundation = std::max(worst_foundation, tm.max_foundation);
      worst_deflection = std::max(worst_deflection, tm.max_deflection);
    }
    j["track_loading"] = {
        {"wheels", per_wheel},
        {"max_rail_deflection_m", flex(worst_deflection)},
        {"max_pad_vertical_N", flex(worst_pad)},
        {"max_sleeper_foundation_N", flex(worst_foundation)},
        {"max_dynamic_factor_Qmax_over_Q0", value(worst_factor)},
        {"partial", track_load_partial_},
        {"what", flexible ? "after skip_time: the largest downward rail deflection under each wheel; the largest "
                            "rail-seat load (the pad's force on the rail, + up) and foundation force (+ up) of the "
                            "sleeper nearest to the wheel, spring and damper forces (rails.csv pad_Fz, sleeper_Fz); "
                            "the largest unfiltered Q over Q0 (docs/cosim.md section 4)"
                          : "after skip_time: the largest unfiltered Q over Q0; the rail deflection and the pad and "
                            "sleeper loads need the FE track (docs/cosim.md section 4)"}};
  }
  j["limits"] = {
      {"Y_over_Q_Nadal_EN14363", kNadal},
      {"track_shift_force_Prudhomme_N", prudhomme},
      {"track_shift_force_Prudhomme_formula", "10e3 + P/3, P the static axle load in N (axles.*.static_axle_load_P_N)"},
      {"wheel_unloading_EN14363", kUnloading}};
  const bool have = any && !axle_max_.empty();
  json checks;
  checks["Y_over_Q_Nadal"] = {{"max", have ? json(worst_y_q) : json(nullptr)},
                              {"limit", kNadal},
                              {"wheel", have ? json(worst_y_q_wheel) : json(nullptr)},
                              {"t", have ? json(t_y_q) : json(nullptr)},
                              {"pass", have ? json(worst_y_q <= kNadal) : json(nullptr)}};
  checks["wheel_unloading"] = {{"max", have ? json(worst_unloading) : json(nullptr)},
                               {"limit", kUnloading},
                               {"wheel", have ? json(worst_unloading_wheel) : json(nullptr)},
                               {"t", have ? json(t_unloading) : json(nullptr)},
                               {"pass", have ? json(worst_unloading <= kUnloading) : json(nullptr)}};
  checks["track_shift_force_Prudhomme"] = {{"max_N", have ? json(worst_sum_y) : json(nullptr)},
                                           {"limit_N", have ? json(worst_limit) : json(nullptr)},
                                           {"max_over_limit", have ? json(worst_ratio) : json(nullptr)},
                                           {"axle", have ? json(worst_axle) : json(nullptr)},
                                           {"t", have ? json(t_sum_y) : json(nullptr)},
                                           {"pass", have ? json(worst_ratio <= 1.0) : json(nullptr)}};
  checks["note"] = have ? "maxima of the unfiltered output samples after skip_time (EN 14363 evaluates 2 m sliding "
                          "means of filtered signals: these checks are on the safe side)"
                        : "no output at or after skip_time: nothing to check";
  j["checks"] = checks;
  j["limits_pass"] =
      have ? json(worst_y_q <= kNadal && worst_unloading <= kUnloading && worst_ratio <= 1.0) : json(nullptr);
  // The EN 14363 / EN 12299 assessment of the recorded histories, and its files.
  std::vector<double> q0(wheel_max_.size());
  AssessmentNames assessment_names;
  for (size_t k = 0; k < axle_max_.size(); ++k) {
    assessment_names.wheelsets.push_back(name_of(k));
    for (int side = 0; side < 2; ++side) {
      assessment_names.wheels.push_back(fmt::format("{}.{}", name_of(k), kSides[side]));
      q0[2 * k + static_cast<size_t>(side)] = wheel_max_[2 * k + static_cast<size_t>(side)].q0;
    }
  }
  assessment_names.bogie_frames = model_.run.vehicle.bogie_frames;
  const cosim::RunAssessmentInput input = cosim::MakeRunAssessmentInput(model_, parameters_, q0);
  const cosim::RunAssessmentOptions options;
  const cosim::RunAssessment assessment = cosim::AssessRun(history_.history(), input, options);
  const json sections = WriteRunAssessment(dir_, assessment_names, history_.history(), history_.floor_points(), input,
                                           options, assessment);
  j["en14363"] = sections["en14363"];
  j["en12299"] = sections["en12299"];
  j["curving"] = sections["curving"];
  const std::string text = j.dump(2);
  std::ofstream(dir_ + "/summary.json") << text << "\n";
  vehicle_writer_->Finish("", "");
  return text;
}

}  // namespace ferro::results
