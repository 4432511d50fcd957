#include "cosim/cosimulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"
#include "multibody/euler_parameters.h"
#include "multibody/state_layout.h"

namespace ferro::cosim {

namespace {

const std::string& BodyName(const CoupledModel& m, int b) { return m.vehicle.bodies[static_cast<size_t>(b)].name; }

Vec3 Position(const multibody::State& s, int b) { return multibody::Position(s.q, multibody::BodyIndex(b)); }
Mat3 Rotation(const multibody::State& s, int b) {
  return multibody::RotationFromEulerParameters(multibody::EulerParameters(s.q, multibody::BodyIndex(b)));
}
void SetPose(multibody::State* s, int b, const Vec3& p, const Mat3& R) {
  multibody::Position(s->q, multibody::BodyIndex(b)) = p;
  multibody::EulerParameters(s->q, multibody::BodyIndex(b)) = multibody::EulerParametersFromRotation(R);
}

/* Where the run file placed the error: the run spec's own location. */
[[noreturn]] void Fail(const CoupledModel& m, const std::string& what) {
  throw InputError(
      fmt::format("{}:{}:{}: error: run: {}\n", m.run.where.file, m.run.where.line, m.run.where.column, what));
}

}  // namespace

multibody::SimulationConfig VehicleIntegratorConfig(const RunSpec& run, double duration, TrackFlexibility flexibility) {
  multibody::SimulationConfig c;
  c.method = run.vehicle_bdf ? multibody::SimulationConfig::Method::kBdf : multibody::SimulationConfig::Method::kAdams;
  c.t_end = duration;
  const bool flexible = flexibility == TrackFlexibility::kFlexible;
  c.output_step = flexible ? run.track_time_step : run.track_time_step * run.output_every;
  c.stop_at_outputs = flexible;
  c.relative_tolerance = run.vehicle_rtol;
  c.absolute_tolerance = run.vehicle_atol;
  c.max_step = run.vehicle_max_step;
  c.max_steps_per_output = 200000;
  return c;
}

double WindowOffset(const CoupledModel& model, double s_centre) {
  FERRO_THROW_UNLESS(model.track_model && model.window_model, "WindowOffset: no window");
  const auto& full = model.track_model->sleepers();
  const auto& win = model.window_model->sleepers();
  FERRO_THROW_UNLESS(full.size() >= 2 && win.size() >= 2, "WindowOffset: too few sleepers");
  const double bay = win[1].s - win[0].s;
  const double base = full[0].s - win[0].s;
  const double desired = s_centre - 0.5 * model.window_model->length();
  return base + bay * std::round((desired - base) / bay);
}

PreparedVehicle PrepareVehicle(const CoupledModel& m, const RunParameters& p) {
  const RunSpec& run = m.run;
  const TrackReference& ref = *m.reference;
  PreparedVehicle out;
  multibody::State st = m.vehicle_initial;
  const int n = m.vehicle.num_bodies();

  // 1. Place the vehicle: its file frame (x along, z = 0 top of rail) on the track frame at
  //    start_s, shifted laterally by the initial offset and turned by the initial yaw.
  Eigen::Isometry3d X_WV = ref.FrameAt(run.start_s);
  X_WV.translate(Vec3(0.0, p.initial_lateral_offset, 0.0));
  X_WV.rotate(Eigen::AngleAxisd(p.initial_yaw, Vec3::UnitZ()));
  for (int b = 0; b < n; ++b) SetPose(&st, b, X_WV * Position(st, b), X_WV.linear() * Rotation(st, b));

  // 2. The vehicle on the track: every wheelset within it, for the whole run.
  const double r0 = 0.5 * (m.contact_geometry.nominal_radius(contact::Side::kLeft) +
                           m.contact_geometry.nominal_radius(contact::Side::kRight));
  // The stations from the vehicle file's x (exact on a straight start; the projection below
  // clamps to the track and would hide a car placed beyond its end).
  double s_min = 1e300, s_max = -1e300;
  for (int b : m.wheelsets) {
    const double s_file = run.start_s + Position(m.vehicle_initial, b).x();
    s_min = std::min(s_min, s_file);
    s_max = std::max(s_max, s_file);
  }
  const double margin = 2.0;
  const double travel = p.speed * p.duration;
  if (s_min < ref.s_begin() + margin || s_max + travel > ref.s_end() - margin) {
    Fail(m, fmt::format("the vehicle does not stay on the track: its wheelsets span s = {:.2f} … {:.2f} m at "
                        "start and travel {:.2f} m ({:.1f} km/h for {} s), the track runs from s = {:.2f} to "
                        "{:.2f} m (keep {} m clear at both ends); hint: change start_s, duration or speed, or "
                        "use a longer track",
                        s_min, s_max, travel, 3.6 * p.speed, p.duration, ref.s_begin(), ref.s_end(), margin));
  }
  // On a curve, a transition or a cant ramp the rigid placement leaves the wheelsets off the
  // rails (a 21 m car in the clothoid of R = 600 m: 80 mm at its ends): then every body goes to
  // the track frame at its own station start_s + x, keeping its lateral and vertical place and its
  // orientation relative to that frame, as the car stands on the curved track; the statics below
  // settle the suspension to it. (On a straight start the rigid placement is kept: the same bits.)
  const Eigen::Isometry3d X_W0 = ref.FrameAt(run.start_s);
  bool straight = true;
  for (int b = 0; b < n; ++b) {
    const double x = Position(m.vehicle_initial, b).x();
    const Eigen::Isometry3d X_Wx = ref.FrameAt(run.start_s + x);
    straight = straight && (X_Wx.translation() - X_W0 * Vec3(x, 0.0, 0.0)).norm() < 1e-9 &&
               (X_Wx.linear() - X_W0.linear()).norm() < 1e-12;
  }
  if (!straight) {
    for (int b = 0; b < n; ++b) {
      const Vec3 p_file = Position(m.vehicle_initial, b);
      Eigen::Isometry3d X_WB = ref.FrameAt(run.start_s + p_file.x());
      X_WB.translate(Vec3(0.0, p.initial_lateral_offset, 0.0));
      X_WB.rotate(Eigen::AngleAxisd(p.initial_yaw, Vec3::UnitZ()));
      SetPose(&st, b, X_WB * Vec3(0.0, p_file.y(), p_file.z()), X_WB.linear() * Rotation(m.vehicle_initial, b));
    }
    if (m.vehicle.num_constraints() > 0) multibody::AssembleConfiguration(m.vehicle, &st);
  }
  for (int b : m.wheelsets) {
    const double s = ref.Project(Position(st, b), run.start_s);
    const Eigen::Isometry3d X_WT = ref.FrameAt(s);
    const Vec3 p_T = X_WT.inverse() * Position(st, b);
    if (std::abs(p_T.z() - r0) > 5e-3 || std::abs(p_T.y() - p.initial_lateral_offset) > 5e-3) {
      Fail(m, fmt::format("wheelset '{}' is not seated on the rails at start: its axle centre is {:.1f} mm "
                          "above the top of rail and {:.1f} mm off the track centre; expected the nominal "
                          "rolling radius {:.1f} mm (± 5 mm) above the rails and the initial offset {:.1f} mm; "
                          "hint: in the vehicle file, place the wheelsets at z = r0 with z = 0 the top of rail",
                          BodyName(m, b), 1e3 * p_T.z(), 1e3 * p_T.y(), 1e3 * r0, 1e3 * p.initial_lateral_offset));
    }
  }
  if (m.window_model && m.run.extent == FlexibleTrackExtent::kWindow &&
      (s_max - s_min) + 2.0 * 8.0 > m.window_model->length()) {
    Fail(m, fmt::format("the track window ({:.1f} m) is too short for the vehicle: its wheelsets span {:.2f} m and "
                        "the window needs 8 m of track beyond the first and the last; hint: set "
                        "track.window_length ≥ {:.0f}",
                        m.window_model->length(), s_max - s_min, s_max - s_min + 16.0 + 1.0));
  }

  // 3. Statics with every wheelset held where it is: the suspension settles, and the holding
  //    joints' reactions are the static wheel loads.
  multibody::Model held = m.vehicle;
  for (int b : m.wheelsets) {
    multibody::Joint j;
    j.name = "hold_" + BodyName(m, b);
    j.type = multibody::JointType::kFixed;
    j.body_i = multibody::kGround;
    j.body_j = multibody::BodyIndex{b};
    j.frame_i.p_BF = Position(st, b);
    j.frame_i.R_BF = Rotation(st, b);
    held.joints.push_back(j);
  }
  held.Finalize();
  multibody::State held_state = st;
  held_state.v.setZero();
  const multibody::StaticResult sr = SolveStaticEquilibrium(held, nullptr, multibody::StaticConfig{}, &held_state);
  if (!sr.converged) {
    throw NumericalError(
        fmt::format("vehicle statics (wheelsets held) did not converge in {} iterations, residual "
                    "{:.3g} N; hint: check the suspension preloads and stiffnesses",
                    sr.iterations, sr.residual));
  }
  multibody::Workspace ws = held.MakeWorkspace();
  multibody::CalcAccelerations(held, held_state, nullptr, &ws);
  std::vector<multibody::JointReaction> reactions;
  multibody::CalcJointReactions(held, held_state, ws, &reactions);
  const size_t first_hold = m.vehicle.joints.size();
  const double b_c = 0.5 * (m.contact_geometry.tape_offset(contact::Side::kLeft) +
                            m.contact_geometry.tape_offset(contact::Side::kRight));
  out.wheel_loads.assign(2 * m.wheelsets.size(), 0.0);
  for (int b = 0; b < n; ++b)
    out.total_weight += m.vehicle.bodies[static_cast<size_t>(b)].mass * m.vehicle.gravity_W.norm();

  // 4. Each wheelset pressed into its rails by its load; the rest of the vehicle follows it down.
  double dz_sum = 0.0;
  contact::ContactSearchWorkspace search;
  std::vector<bool> moved(static_cast<size_t>(n), false);
  for (size_t k = 0; k < m.wheelsets.size(); ++k) {
    const int b = m.wheelsets[k];
    const double s = ref.Project(Position(held_state, b), run.start_s);
    // The wheelset sits on the rails as they are, irregularities included: their common lateral
    // and vertical offset and their cross level (as a roll of the section). The gauge component,
    // which no rigid motion of the pair reproduces, stays: seating on full irregularities can
    // leave a wheel far off its load (1.7 MN measured on db_low), which is why a run fades the
    // irregularities in ahead of the car (run.irregularity_run_in, io/run_file.cpp).
    Eigen::Isometry3d X_WT = ref.FrameAt(s);
    if (!m.irregularities.empty()) {
      const track::RailOffset right = m.irregularities.Rail(0, s), left = m.irregularities.Rail(1, s);
      X_WT.translate(Vec3(0.0, 0.5 * (right.lateral + left.lateral), 0.5 * (right.vertical + left.vertical)));
      X_WT.rotate(Eigen::AngleAxisd((left.vertical - right.vertical) / ref.RailAxisDistance(s), Vec3::UnitX()));
    }
    const Mat3 R_TW = X_WT.linear().transpose();
    const Vec3 F = R_TW * reactions[first_hold + k].f_W;
    const Vec3 M = R_TW * reactions[first_hold + k].t_W;
    const double q_left = 0.5 * (F.z() + M.x() / b_c), q_right = 0.5 * (F.z() - M.x() / b_c);
    if (!(q_left > 0.0 && q_right > 0.0)) {
      Fail(m, fmt::format("wheelset '{}' carries no load on a wheel at rest (left {:.0f} N, right {:.0f} N); "
                          "hint: check the vehicle's masses and suspension",
                          BodyName(m, b), q_left, q_right));
    }
    out.wheel_loads[2 * k] = q_left;
    out.wheel_loads[2 * k + 1] = q_right;
    Eigen::Isometry3d X_WS_old = Eigen::Isometry3d::Identity();
    X_WS_old.linear() = Rotation(held_state, b);
    X_WS_old.translation() = Position(held_state, b);
    const Eigen::Isometry3d X_TS_old = X_WT.inverse() * X_WS_old;
    const Mat3& R = X_TS_old.linear();
    const double yaw = std::atan2(-R(0, 1), R(1, 1));
    std::array<contact::WheelForces, 2> forces;
    contact::WheelsetPose pose;
    try {
      pose = contact::SolveLoadedContact(m.contact_geometry, m.contact_parameters, X_TS_old.translation().y(), yaw,
                                         0.5 * (q_left + q_right), std::max(p.speed, 0.1), &search, &forces);
    } catch (const Error& e) {
      Fail(m, fmt::format("wheelset '{}' cannot be seated on the rails at {:.1f} mm lateral offset: {}", BodyName(m, b),
                          1e3 * X_TS_old.translation().y(), e.what()));
    }
    pose.pitch = 0.0;
    Eigen::Isometry3d X_TS = m.contact_geometry.PoseToTransform(pose);
    X_TS.translation().x() = X_TS_old.translation().x();
    const Eigen::Isometry3d X_WS = X_WT * X_TS;
    dz_sum += X_WS.translation().z() - Position(held_state, b).z();
    // The bodies jointed to the wheelset (its axleboxes) take the same rigid motion, so that the
    // joints stay closed and the assembly below does not undo the seating.
    const Eigen::Isometry3d motion = X_WS * X_WS_old.inverse();
    for (const multibody::Joint& j : m.vehicle.joints) {
      int other = -1;
      if (j.body_i.value == b && !j.body_j.is_ground()) other = j.body_j.value;
      if (j.body_j.value == b && !j.body_i.is_ground()) other = j.body_i.value;
      if (other < 0 || moved[static_cast<size_t>(other)]) continue;
      SetPose(&held_state, other, motion * Position(held_state, other), motion.linear() * Rotation(held_state, other));
      moved[static_cast<size_t>(other)] = true;
    }
    SetPose(&held_state, b, X_WS.translation(), X_WS.linear());
    moved[static_cast<size_t>(b)] = true;
  }
  const double dz = dz_sum / static_cast<double>(m.wheelsets.size());
  for (int b = 0; b < n; ++b)
    if (!moved[static_cast<size_t>(b)]) multibody::Position(held_state.q, multibody::BodyIndex(b)).z() += dz;

  // 5. Forward speed along the track and the wheelsets' spin V/r0 about their axles.
  const Vec3 t_W = ref.FrameAt(run.start_s).linear().col(0);
  held_state.v.setZero();
  for (int b = 0; b < n; ++b) multibody::Velocity(held_state.v, multibody::BodyIndex(b)) = p.speed * t_W;
  for (int b : m.wheelsets)
    multibody::AngularVelocity(held_state.v, multibody::BodyIndex(b)) = Vec3(0.0, p.speed / r0, 0.0);
  held_state.t = 0.0;
  multibody::AssembleConfiguration(m.vehicle, &held_state);
  out.initial = held_state;
  return out;
}

std::unique_ptr<FlexibleTrack> MakeFlexibleTrack(const CoupledModel& model, const ExchangeBuffers& x) {
  const bool window = model.run.extent == FlexibleTrackExtent::kWindow;
  FERRO_THROW_UNLESS(window ? model.window_model.has_value() : model.track_model.has_value(),
                     "MakeFlexibleTrack: the FE track is not built");
  double s_centre = 0.0;
  for (int w = 0; w < x.n_wheels; ++w) s_centre += x.stations[static_cast<size_t>(w)];
  s_centre /= std::max(1, x.n_wheels);
  return std::make_unique<FlexibleTrack>(window ? *model.window_model : *model.track_model, model.track_integrator,
                                         model.track_gravity, window, window ? WindowOffset(model, s_centre) : 0.0);
}

void InProcessTrack::Initialize(VehicleSide* vehicle, ExchangeBuffers* x) {
  vehicle->InitialLoads(x);
  track_ = MakeFlexibleTrack(*model_, *x);
  track_->InitializeStatic(*x);
  track_->SampleState(x);
  track_->CalcSleeperLoads(x->stations, x->n_wheels, &x->sleepers);
  vehicle->SetInitialRail(*x);
}

namespace {
[[noreturn]] void RefuseCheckpoint() {
  throw Error(
      "checkpoints: the track in another program (run.deployment: mapped) is not checkpointed; "
      "hint: run.deployment: in_process, or run.checkpoint_every: 0");
}
}  // namespace

void TrackCoupling::SaveState(const std::string&, StateArchive*) const { RefuseCheckpoint(); }

void TrackCoupling::RestoreState(const std::string&, const StateArchive&) { RefuseCheckpoint(); }

double CheckpointTime(const StateArchive& checkpoint) { return checkpoint.Number("run.t"); }

RunOutcome RunVehicle(const CoupledModel& model, const RunParameters& parameters, TrackCoupling* coupling,
                      RunObserver* observer, const RunCheckpoints* checkpoints) {
  const auto t_wall = std::chrono::steady_clock::now();
  const RunSpec& run = model.run;
  RunOutcome outcome;
  const PreparedVehicle pv = PrepareVehicle(model, parameters);
  VehicleSide vehicle(model.vehicle, model.wheelsets, model.contact_geometry, model.contact_parameters,
                      *model.reference, model.irregularities, pv.wheel_loads, run.derailment);
  vehicle.SetInitialState(pv.initial);
  ExchangeBuffers x;
  if (coupling != nullptr) coupling->Initialize(&vehicle, &x);
  const TrackFlexibility flexibility = coupling != nullptr ? TrackFlexibility::kFlexible : TrackFlexibility::kRigid;

  if (coupling == nullptr && run.rail_body.enabled) {
    vehicle.EnableRailBodies(run.rail_body);
    vehicle.SeatOnRailBodies();
  }
  multibody::Simulator sim(model.vehicle, VehicleIntegratorConfig(run, parameters.duration, flexibility));
  sim.SetAppliedForce(
      [&vehicle](const multibody::State& s, multibody::ExternalLoads* l) { vehicle.AddContactForces(s, l); });
  if (vehicle.num_rail_body_states() > 0) {
    sim.SetAuxiliaryStates(vehicle.num_rail_body_states(), run.vehicle_atol,
                           [&vehicle](const multibody::State& s, double* d) { vehicle.CalcRailBodyDerivatives(s, d); });
  }
  std::array<WheelsetOutput, kMaxWheelsets> wheelset_out{};
  std::array<WheelOutput, kMaxWheels> wheel_out{};
  long step = 0;
  track::StepReport last{};
  const int every = coupling != nullptr ? std::max(1, run.output_every) : 1;
  const double t0 = vehicle.mutable_initial_state()->t;

  // A continuation from a checkpoint: every part of the run back to its state there.
  const StateArchive* resume = checkpoints != nullptr ? checkpoints->resume_from : nullptr;
  multibody::State start = *vehicle.mutable_initial_state();
  multibody::Continuation from;
  double wall_before = 0.0;
  const char* track_kind = coupling != nullptr ? "flexible" : "rigid";
  if (resume != nullptr) {
    if (resume->Text("run.track") != track_kind)
      throw Error(fmt::format("checkpoint: written by a run on {} track; this run is on {} track",
                              resume->Text("run.track"), track_kind));
    start.t = resume->Number("run.t");
    resume->GetVector("vehicle.q", &start.q);
    resume->GetVector("vehicle.v", &start.v);
    resume->GetVector("vehicle.aux", &start.aux);
    from.t0 = resume->Number("vehicle.t0");
    from.output_index = resume->Integer("vehicle.output_index");
    from.dissipated = resume->Number("vehicle.dissipated");
    from.external_work = resume->Number("vehicle.external_work");
    from.steps = resume->Integer("vehicle.steps");
    from.rhs_evaluations = resume->Integer("vehicle.rhs_evaluations");
    vehicle.RestoreState("coupling.", *resume);
    resume->GetBytes("exchange", &x);
    if (coupling != nullptr) coupling->RestoreState("track.", *resume);
    step = resume->Integer("run.step");
    outcome.track_iterations = resume->Integer("run.track_iterations");
    // (A checkpoint written before the solves were counted has none.)
    outcome.track_solves = resume->Has("run.track_solves") ? resume->Integer("run.track_solves") : 0;
    resume->GetBytes("run.last_track_step", &last);
    wall_before = resume->Number("run.wall_seconds");
    if (observer != nullptr) observer->RestoreState("observer.", *resume);
    outcome.t_end = start.t;
    outcome.steps = step;
  }
  const double checkpoint_every = checkpoints != nullptr && checkpoints->write ? checkpoints->every : 0.0;
  const auto next_checkpoint_after = [checkpoint_every](double t) {
    return checkpoint_every > 0.0 ? (std::floor(t / checkpoint_every + 1e-9) + 1.0) * checkpoint_every : 1e300;
  };
  double next_checkpoint = next_checkpoint_after(start.t);
  const auto write_checkpoint = [&](const multibody::OutputSample& sample) {
    StateArchive a;
    const multibody::State& st = *sample.state;
    a.PutText("run.track", track_kind);
    a.PutNumber("run.t", st.t);
    a.PutVector("vehicle.q", st.q);
    a.PutVector("vehicle.v", st.v);
    a.PutVector("vehicle.aux", st.aux);
    a.PutNumber("vehicle.t0", t0);
    a.PutInteger("vehicle.output_index", sample.output_index);
    a.PutNumber("vehicle.dissipated", sample.dissipated);
    a.PutNumber("vehicle.external_work", sample.external_work);
    a.PutInteger("vehicle.steps", sample.steps);
    a.PutInteger("vehicle.rhs_evaluations", sample.rhs_evaluations);
    vehicle.SaveState("coupling.", &a);
    a.PutBytes("exchange", x);
    if (coupling != nullptr) coupling->SaveState("track.", &a);
    a.PutInteger("run.step", step);
    a.PutInteger("run.track_iterations", outcome.track_iterations);
    a.PutInteger("run.track_solves", outcome.track_solves);
    a.PutBytes("run.last_track_step", last);
    a.PutNumber("run.wall_seconds",
                wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall).count());
    if (observer != nullptr) observer->SaveState("observer.", &a);
    checkpoints->write(&a);
    // What follows must not depend on the integrator's history before this point, which a
    // continuation from the checkpoint does not have.
    sim.RequestRestart();
  };
  const auto on_output = [&](const multibody::OutputSample& sample) {
    const bool first = sample.state->t <= t0;
    if (!first) {
      ++step;
      if (coupling != nullptr) {
        vehicle.SetCurrentState(sample.state);
        last = coupling->Step(&vehicle, &x);
        outcome.track_iterations += last.iterations;
        outcome.track_solves += last.solves;
      }
    }
    outcome.t_end = sample.state->t;
    outcome.steps = step;
    if (!first && step % every != 0) return true;
    vehicle.CalcOutputs(*sample.state, &wheelset_out, &wheel_out);
    RunFrame frame;
    frame.t = sample.state->t;
    frame.step = step;
    frame.vehicle = &sample;
    frame.wheelsets = &wheelset_out;
    frame.wheels = &wheel_out;
    frame.num_wheelsets = vehicle.num_wheelsets();
    frame.coupling = &vehicle;
    frame.track = coupling != nullptr ? coupling->track() : nullptr;
    frame.last_track_step = last;
    frame.track_iterations = outcome.track_iterations;
    const bool go_on = observer == nullptr || observer->OnFrame(frame);
    if (go_on && frame.t >= next_checkpoint - 1e-9 && frame.t < parameters.duration - 1e-9) {
      write_checkpoint(sample);
      next_checkpoint = next_checkpoint_after(frame.t);
    }
    return go_on;
  };
  try {
    if (resume != nullptr) {
      sim.Continue(start, from, on_output);
    } else {
      sim.Run(start, on_output);
    }
    outcome.completed = outcome.t_end >= parameters.duration - 1e-9;
    if (!outcome.completed) outcome.failure = "stopped by the observer";
  } catch (const ModelValidityError& e) {
    outcome.completed = false;
    outcome.outside_validity = true;
    outcome.failure = e.what();
  } catch (const NumericalError& e) {
    outcome.completed = false;
    outcome.failure = e.what();
  }
  outcome.vehicle_rhs = sim.rhs_evaluations();
  outcome.wall_seconds = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall).count();
  return outcome;
}

RunOutcome RunInProcess(const CoupledModel& model, const RunParameters& parameters, TrackFlexibility flexibility,
                        RunObserver* observer, const RunCheckpoints* checkpoints) {
  if (flexibility == TrackFlexibility::kRigid) return RunVehicle(model, parameters, nullptr, observer, checkpoints);
  InProcessTrack track(model);
  return RunVehicle(model, parameters, &track, observer, checkpoints);
}

}  // namespace ferro::cosim
