// The vehicle–track co-simulation against independent references: S1002 on 60E1 against the wavelength from
// its equivalent conicity; the flexible-track solution tending to the rigid-track one as the
// track stiffens; convergence in the exchange step; bad starts.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "common/error.h"
#include "contact/wheel_rail_contact.h"
#include "cosim/hunting_analysis.h"
#include "cosim_test_models.h"

namespace ferro::cosim {
namespace {

using test::FlexibleWheelsetModel;
using test::FreeWheelsetModel;

class Recorder final : public RunObserver {
 public:
  std::vector<double> t, y, q;
  bool OnFrame(const RunFrame& f) override {
    t.push_back(f.t);
    y.push_back((*f.wheelsets)[0].y);
    q.push_back((*f.wheels)[0].Q);
    return true;
  }
};

TEST(FreeWheelset, S1002On60E1HuntsAtTheWavelengthOfItsEquivalentConicity) {
  const double V = 5.0;
  const CoupledModel m = FreeWheelsetModel(test::S1002Setup(), 1500.0, V, 16.0);
  Recorder rec;
  const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rec);
  ASSERT_TRUE(out.completed) << out.failure;
  HuntingAnalysisOptions o;
  o.skip_time = 2.0;
  o.speed = V;
  const HuntingMetrics h = AnalyseHunting(rec.t, rec.y, o);
  ASSERT_GE(h.peaks.size(), 4u);
  // Equivalent conicity at the simulated amplitude: EN 15302's Δr(y) (profiles translated, zero
  // roll) and its reference procedure, the wavelength of the kinematic oscillation it drives.
  double amplitude = 0.0;
  for (const HuntingPeak& p : h.peaks) amplitude += std::abs(p.y - h.equilibrium) / static_cast<double>(h.peaks.size());
  std::vector<double> ys;
  for (int k = -120; k <= 120; ++k) ys.push_back(1e-4 * k);
  const std::vector<double> dr =
      contact::CalcRollingRadiusDifference(m.contact_geometry, ys, contact::RigidSeat::kLevelWheels);
  std::vector<double> centres;
  const std::vector<double> lambda_e =
      contact::CalcEquivalentConicity(ys, dr, {amplitude}, contact::ConicityMethod::kNonlinearIntegration, &centres);
  const double b = m.contact_geometry.tape_offset(contact::Side::kLeft);
  const double klingel = 2.0 * M_PI * std::sqrt(test::kR0 * b / lambda_e[0]);
  std::printf("  S1002/60E1 1:40: amplitude %.2f mm, tan γe %.4f, wavelength %.3f m vs %.3f m from γe (%+.2f %%)\n",
              1e3 * amplitude, lambda_e[0], h.wavelength, klingel, 100.0 * (h.wavelength / klingel - 1.0));
  // The kinematic oscillation leaves out the gravitational stiffness of the contact angle
  // difference and the creep (the wheelset is not creep-free), a few per cent (Wickens 2003,
  // §3.3); 5 % bounds them (measured +0.9 %, +2.1 % with the harmonic linearisation of the rolled
  // wheelset's Δr used before).
  constexpr double kHarmonicLinearisationRelTol = 0.05;
  EXPECT_NEAR(h.wavelength / klingel, 1.0, kHarmonicLinearisationRelTol * ferro::test::TolScale());
}

/* max |a − b| over the common output times after t0 (the records share their times). */
double MaxDifference(const std::vector<double>& ta, const std::vector<double>& a, const std::vector<double>& tb,
                     const std::vector<double>& b, double t0) {
  double worst = 0.0;
  size_t j = 0;
  for (size_t i = 0; i < ta.size(); ++i) {
    if (ta[i] < t0) continue;
    while (j + 1 < tb.size() && tb[j] < ta[i] - 1e-9) ++j;
    if (std::abs(tb[j] - ta[i]) > 1e-9) continue;
    worst = std::max(worst, std::abs(a[i] - b[j]));
  }
  return worst;
}

TEST(CoupledRun, FlexibleTrackTendsToTheRigidOneAsItStiffens) {
  const double V = 10.0, T = 0.4;
  Recorder rigid;
  {
    CoupledModel m = FlexibleWheelsetModel(test::ConeSetup(), 1500.0, V, T, 48.0, 1.0, 1e-4);
    m.run.rail_body.enabled = false;  // the limit of an infinitely stiff track: immovable rails
    ASSERT_TRUE(RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &rigid).completed);
  }
  double previous = 1e300;
  for (double scale : {1.0, 10.0, 100.0}) {
    const CoupledModel m = FlexibleWheelsetModel(test::ConeSetup(), 1500.0, V, T, 48.0, scale, 1e-4);
    Recorder flex;
    const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kFlexible, &flex);
    ASSERT_TRUE(out.completed) << out.failure;
    const double dy = MaxDifference(flex.t, flex.y, rigid.t, rigid.y, 0.05);
    const double dq = MaxDifference(flex.t, flex.q, rigid.t, rigid.q, 0.05);
    std::printf(
        "  stiffness ×%-4g: max |y_flex − y_rigid| %.3e m, max |Q_flex − Q_rigid| %.1f N, %.2f iterations/step\n",
        scale, dy, dq, static_cast<double>(out.track_iterations) / out.steps);
    // Each tenfold stiffening must bring the wheel load closer to the rigid-track one.
    EXPECT_LT(dq, previous);
    previous = dq;
  }
  // At ×100 the track deflects 1/100 as much: the load ripple of the sleeper passing and of the
  // start on the deflected track is then within 1 % of the static wheel load.
  constexpr double kRippleFraction = 0.01;
  const double static_wheel_load = 1500.0 * 9.81 / 2.0;  // N
  EXPECT_LT(previous, kRippleFraction * static_wheel_load * ferro::test::TolScale());
}

TEST(CoupledRun, ConvergesInTheExchangeStep) {
  const double V = 10.0, T = 0.1;
  Recorder ref;
  const CoupledModel fine = FlexibleWheelsetModel(test::ConeSetup(), 1500.0, V, T, 48.0, 1.0, 2.5e-5);
  ASSERT_TRUE(RunInProcess(fine, DefaultRunParameters(fine.run), TrackFlexibility::kFlexible, &ref).completed);
  std::vector<double> errors;
  for (double dt : {2e-4, 1e-4, 5e-5}) {
    Recorder r;
    const CoupledModel m = FlexibleWheelsetModel(test::ConeSetup(), 1500.0, V, T, 48.0, 1.0, dt);
    const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kFlexible, &r);
    ASSERT_TRUE(out.completed) << out.failure;
    errors.push_back(MaxDifference(r.t, r.q, ref.t, ref.q, 0.0));
    std::printf("  Δt = %.0e s: max |Q − Q_ref(Δt = 2.5e-5)| = %.2f N\n", dt, errors.back());
  }
  // The staggered exchange is first order in Δt (the vehicle sees the rail extrapolated over the
  // step) and Newmark second order: halving Δt must at least halve... allow 1.6× per halving
  // (order ≥ 0.7) for the reference's own error.
  EXPECT_GT(errors[0] / errors[1], 1.6);
  EXPECT_GT(errors[1] / errors[2], 1.6);
}

TEST(CoupledRun, AWheelsetNotSeatedOnTheRailsIsAnInputError) {
  CoupledModel m = FreeWheelsetModel(test::ConeSetup(), 1500.0, 5.0, 1.0);
  multibody::Position(m.vehicle_initial.q, multibody::BodyIndex{0}).z() += 0.02;  // 20 mm above the rails
  try {
    RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, nullptr);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not seated on the rails"), std::string::npos) << e.what();
  }
}

TEST(CoupledRun, AVehicleRunningOffTheTrackIsAnInputError) {
  CoupledModel m = FreeWheelsetModel(test::ConeSetup(), 1500.0, 25.0, 20.0, 400.0);  // 500 m of travel
  try {
    RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, nullptr);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not stay on the track"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ferro::cosim

namespace ferro::cosim {
namespace {

/* E_vehicle + E_track + E_Hertz along a run (no damping anywhere, no creep: conservative). */
class EnergyRecorder final : public RunObserver {
 public:
  std::vector<double> t, total, track, hertz;
  bool OnFrame(const RunFrame& f) override {
    double eh = 0.0;
    for (int w = 0; w < 2 * f.num_wheelsets; ++w) eh += (*f.wheels)[static_cast<size_t>(w)].hertz_energy;
    const double et = f.track != nullptr ? f.track->Energy() : 0.0;
    t.push_back(f.t);
    track.push_back(et);
    hertz.push_back(eh);
    total.push_back(f.vehicle->energy.total() + et + eh);
    return true;
  }
};

CoupledModel ConservativeModel(double dt) {
  CoupledModel m = test::FlexibleWheelsetModel(test::ConeSetup(), 1500.0, 10.0, 0.2, 48.0, 1.0, dt);
  m.run.vehicle_rtol = 1e-10;  // the forward kinetic energy (75 kJ) must not hide the balance
  m.run.vehicle_atol = 1e-12;
  m.contact_parameters.normal.law = contact::NormalDampingLaw::kNone;
  m.contact_parameters.creep_model = contact::CreepModel::kPolach;
  m.contact_parameters.friction = 0.0;  // no tangential force: the wheelset slides freely
  for (auto& [name, st] : m.track_spec.sleeper_types) st.pad.damping.setZero();
  for (auto& [name, f] : m.track_spec.foundation_types) f.support.damping.setZero();
  for (auto& [name, r] : m.track_spec.rail_types) r.section.rayleigh = {};
  for (auto& [name, g] : m.track_spec.sleeper_geometries)
    for (track::BeamSectionSpec* s : {&g.start, &g.middle, &g.end}) s->rayleigh = {};
  m.track_spec.damping.mode = track::DampingMode::kPerElementType;
  Diagnostics d;
  m.track_model = track::TrackModel::Build(m.track_spec, &d);
  return m;
}

TEST(CoupledRun, EnergyOfTheUndampedCoupledSystemIsConserved) {
  std::vector<double> drift;
  double exchanged = 0.0;
  for (double dt : {2e-4, 1e-4}) {
    EnergyRecorder rec;
    const CoupledModel m = ConservativeModel(dt);
    const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kFlexible, &rec);
    ASSERT_TRUE(out.completed) << out.failure;
    double worst = 0.0, swing = 0.0;
    for (size_t i = 0; i < rec.t.size(); ++i) {
      worst = std::max(worst, std::abs(rec.total[i] - rec.total[0]));
      swing = std::max(swing, std::abs(rec.track[i] - rec.track[0]) + std::abs(rec.hertz[i] - rec.hertz[0]));
    }
    drift.push_back(worst);
    exchanged = swing;
    std::printf("  Δt = %.0e s: max |E(t) − E(0)| = %.3e J; track + Hertz energy swing %.3e J\n", dt, worst, swing);
  }
  // The staggered exchange (the vehicle sees the rail extrapolated over a step) does not conserve
  // energy exactly: its error is first order in Δt (measured: halves with the step) and at
  // Δt = 1e-4 s below a tenth of the energy exchanged between wheelset, contact and track.
  constexpr double kDriftFraction = 0.1;  // of the energy exchanged, at Δt = 1e-4 s
  EXPECT_GT(drift[0] / drift[1], 1.8);
  EXPECT_LT(drift[1], kDriftFraction * exchanged * ferro::test::TolScale());
}

}  // namespace
}  // namespace ferro::cosim

namespace ferro::cosim {
namespace {

TEST(CoupledRun, ANumericalFailureStopsTheRunWithItsTimeAndCauseAndKeepsTheFrames) {
  CoupledModel m = test::FlexibleWheelsetModel(test::ConeSetup(), 1500.0, 10.0, 0.2, 48.0, 1.0, 1e-4);
  m.track_integrator.max_iterations = 2;  // too few for the tolerances: a step does not converge
  m.track_integrator.tol_velocity = 1e-12;
  Recorder rec;
  const RunOutcome out = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kFlexible, &rec);
  EXPECT_FALSE(out.completed);
  EXPECT_NE(out.failure.find("did not converge"), std::string::npos) << out.failure;
  EXPECT_NE(out.failure.find("t = "), std::string::npos) << out.failure;
  EXPECT_GE(rec.t.size(), 1u);  // the frames up to the failure were delivered
}

TEST(CoupledRun, LinearKalkerFarBeyondFrictionStopsTheRunNamingTheWheel) {
  // A free S1002 wheelset started 20 mrad in yaw: its lateral creepage ~0.02 gives linear Kalker
  // forces ~10 μN at once. Such a run stops (exit 1 in `ferro run`) with the time, place, wheel
  // and a hint; with Polach's law (saturating at μN) the same start completes.
  const auto model_with = [](contact::CreepModel creep) {
    CoupledModel m = FreeWheelsetModel(test::S1002Setup(), 1500.0, 10.0, 0.2);
    m.contact_parameters.normal.min_impact_velocity = 1.0;
    m.contact_parameters.creep_model = creep;
    return m;
  };
  const CoupledModel kalker = model_with(contact::CreepModel::kKalkerLinear);
  const CoupledModel polach_model = model_with(contact::CreepModel::kPolach);
  RunParameters yawed = DefaultRunParameters(kalker.run);
  yawed.initial_lateral_offset = 0.0;
  yawed.initial_yaw = 0.02;
  const RunOutcome linear = RunInProcess(kalker, yawed, TrackFlexibility::kRigid, nullptr);
  EXPECT_FALSE(linear.completed);
  EXPECT_NE(linear.failure.find("kalker_linear is outside its validity"), std::string::npos) << linear.failure;
  EXPECT_NE(linear.failure.find("wheelset 'wheelset'"), std::string::npos) << linear.failure;
  const RunOutcome polach = RunInProcess(polach_model, yawed, TrackFlexibility::kRigid, nullptr);
  EXPECT_TRUE(polach.completed) << polach.failure;
}

}  // namespace
}  // namespace ferro::cosim
