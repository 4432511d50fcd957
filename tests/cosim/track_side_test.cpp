/// @file Tests of the track code's half of the coupling (cosim/track_side.h) on its own, with a
/// stand-in vehicle that applies given wheel loads: the rail deflection it samples under a static
/// wheel against Zimmermann's beam on elastic foundation; a track set to its static equilibrium
/// staying there under the same constant loads; and a checkpoint (SaveState/RestoreState) that
/// continues a run with time-varying loads bit for bit.

#include "cosim/track_side.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "../track/paper_validation_spec.h"
#include "common/diagnostics.h"
#include "common/state_archive.h"

namespace ferro::cosim {
namespace {

using test::TolScale;

constexpr double kStation = 15.3;  // a sleeper of the 30 m track, m
constexpr double kPad = 85e6, kFoundation = 4783539.0, kBay = 0.6, kEI = 200e9 * 0.03055e-3;

/* Two wheels (left, right) at kStation loading their rails downwards by q(t) each. */
class GivenLoads final : public VehicleEndpoint {
 public:
  explicit GivenLoads(std::function<double(double)> q) : q_(std::move(q)) {}
  void InitialLoads(ExchangeBuffers* x) override {
    t_ = 0.0;
    Fill(x);
  }
  void SetInitialRail(const ExchangeBuffers&) override {}
  void BeginStep(double t, ExchangeBuffers* x) override {
    t_ = t;
    Fill(x);
  }
  void CalcLoads(ExchangeBuffers* x) override {
    Fill(x);
    for (auto& j : x->jacobian) j.fill(0.0);  // the loads do not depend on the rail
  }
  void EndStep(const ExchangeBuffers&) override {}

 private:
  void Fill(ExchangeBuffers* x) const {
    x->n_wheels = 2;
    for (int w = 0; w < 2; ++w) {
      x->stations[static_cast<size_t>(w)] = kStation;
      RailLoad& l = x->loads[static_cast<size_t>(w)];
      l.count = 1;
      l.contacts[0].s = kStation;
      l.contacts[0].f_T = Vec3(0.0, 0.0, -q_(t_));
      l.contacts[0].m_T = Vec3::Zero();
    }
  }
  std::function<double(double)> q_;
  double t_{0.0};
};

/* Two wheels (left, right) at kStation on a linear contact spring k_c each, their bases at height
   z_w(t): the load on each rail is F_z = −k_c (d_z − z_w) while in contact, so it depends on the
   rail's deflection, and the track side's Newton iterations and load history take part. */
class SpringWheels final : public VehicleEndpoint {
 public:
  SpringWheels(double k_c, std::function<double(double)> z_w) : k_c_(k_c), z_w_(std::move(z_w)) {}
  void InitialLoads(ExchangeBuffers* x) override {
    t_ = 0.0;
    x->n_wheels = 2;
    for (int w = 0; w < 2; ++w) x->rail[static_cast<size_t>(w)] = RailKinematics{};
    CalcLoads(x);
  }
  void SetInitialRail(const ExchangeBuffers&) override {}
  void BeginStep(double t, ExchangeBuffers* x) override {
    t_ = t;
    for (int w = 0; w < 2; ++w) x->stations[static_cast<size_t>(w)] = kStation;
  }
  void CalcLoads(ExchangeBuffers* x) override {
    for (int w = 0; w < 2; ++w) {
      const double d_z = x->rail[static_cast<size_t>(w)].d_T.z();
      RailLoad& l = x->loads[static_cast<size_t>(w)];
      l.count = 1;
      l.contacts[0].s = kStation;
      l.contacts[0].f_T = Vec3(0.0, 0.0, -k_c_ * (d_z - z_w_(t_)));
      l.contacts[0].m_T = Vec3::Zero();
      x->stations[static_cast<size_t>(w)] = kStation;
      x->jacobian[static_cast<size_t>(w)].fill(0.0);
      x->jacobian[static_cast<size_t>(w)][2 * 6 + 2] = -k_c_;  // dF_z/dd_z
    }
  }
  void EndStep(const ExchangeBuffers&) override {}

 private:
  double k_c_;
  std::function<double(double)> z_w_;
  double t_{0.0};
};

/* 30 m of UIC60 on sleepers every 0.6 m, pads 85 MN/m, 4 foundation springs of 4.78 MN/m per
   sleeper, very stiff sleepers, no gravity (the track of the sleeper-load test). */
struct Track {
  std::unique_ptr<track::TrackModel> model;
  std::unique_ptr<FlexibleTrack> flexible;
};
Track MakeTrack() {
  track::TrackSpec spec = track::testing::MakePaperValidationSpec(30.0, kStation);
  spec.static_analysis.include_gravity = false;
  spec.static_loads.clear();
  track::SleeperTypeSpec& s1 = spec.sleeper_types["Sleeper1"];
  s1.pad.stiffness << kPad, kPad, kPad, 1e3, 0.0, 0.0;
  for (auto* part :
       {&spec.sleeper_geometries["A"].start, &spec.sleeper_geometries["A"].middle, &spec.sleeper_geometries["A"].end})
    part->E *= 1e3;
  spec.foundation_types["Foundation1"].support.stiffness << kFoundation, kFoundation, kFoundation, 1e3, 1e3, 1e3;
  Diagnostics d;
  std::optional<track::TrackModel> model = track::TrackModel::Build(spec, &d);
  EXPECT_TRUE(model.has_value()) << d.Format();
  Track t;
  t.model = std::make_unique<track::TrackModel>(std::move(*model));
  track::IntegratorSpec integrator;
  integrator.time_step = 1e-4;
  t.flexible = std::make_unique<FlexibleTrack>(*t.model, integrator, false, false, 0.0);
  return t;
}

TEST(FlexibleTrackSide, SampledRailDeflectionUnderAStaticWheelIsZimmermanns) {
  const double Q = 100e3;
  Track t = MakeTrack();
  GivenLoads vehicle([Q](double) { return Q; });
  ExchangeBuffers x;
  vehicle.InitialLoads(&x);
  t.flexible->InitializeStatic(x);
  t.flexible->SampleState(&x);
  // Zimmermann: support per seat k_d = pad in series with 2 foundation springs, k = k_d/a,
  // β = (k/4EI)^¼, w(0) = Q β/(2k). The smeared model's own error above a sleeper at βa = 0.525
  // is 0.06–0.2 % (the sleeper-load test holds the seat load to the same 3e-3).
  const double kd = 1.0 / (1.0 / kPad + 1.0 / (2.0 * kFoundation)), k = kd / kBay;
  const double beta = std::pow(k / (4.0 * kEI), 0.25);
  const double w0 = Q * beta / (2.0 * k);
  for (int w = 0; w < 2; ++w) {
    const RailKinematics& r = x.rail[static_cast<size_t>(w)];
    EXPECT_NEAR(r.s, kStation, 1e-12);
    EXPECT_NEAR(-r.d_T.z() / w0, 1.0, 3e-3 * TolScale()) << "wheel " << w;
    EXPECT_NEAR(r.d_T.y(), 0.0, 1e-6 * w0);
    EXPECT_EQ(r.d_dot_T, Vec3::Zero());
  }
}

TEST(FlexibleTrackSide, ATrackAtItsStaticEquilibriumStaysThereUnderTheSameConstantLoads) {
  Track t = MakeTrack();
  GivenLoads vehicle([](double) { return 80e3; });
  ExchangeBuffers x;
  vehicle.InitialLoads(&x);
  t.flexible->InitializeStatic(x);
  const VecX u0 = t.flexible->state().u;
  const double scale = u0.cwiseAbs().maxCoeff();
  for (int n = 0; n < 200; ++n) t.flexible->Step(&vehicle, &x);
  // Newmark from an equilibrium with its loads held: u stays put to the solver's round-off.
  EXPECT_NEAR(t.flexible->state().t, 200 * 1e-4, 1e-12);
  EXPECT_LT((t.flexible->state().u - u0).cwiseAbs().maxCoeff(), 1e-9 * scale);
  EXPECT_LT(t.flexible->state().u_dot.cwiseAbs().maxCoeff(), 1e-9 * scale / 1e-4);
}

TEST(FlexibleTrackSide, ARunContinuedFromACheckpointStepsOnBitForBit) {
  // Wheels on 200 MN/m contact springs whose bases move by 0.1 mm at 40 Hz about a 0.3 mm
  // pre-load: the track moves, and the loads follow the rail, so the saved Newmark state, the
  // Newton matrices and the load history all take part in the continued steps.
  const auto z_w = [](double t) { return -3e-4 + 1e-4 * std::sin(2.0 * std::numbers::pi * 40.0 * t); };
  Track t = MakeTrack();
  SpringWheels vehicle(200e6, z_w);
  ExchangeBuffers x;
  vehicle.InitialLoads(&x);
  t.flexible->InitializeStatic(x);
  for (int n = 0; n < 30; ++n) t.flexible->Step(&vehicle, &x);
  StateArchive archive;
  t.flexible->SaveState("track", &archive);
  for (int n = 0; n < 30; ++n) t.flexible->Step(&vehicle, &x);
  const VecX u_straight = t.flexible->state().u, v_straight = t.flexible->state().u_dot;

  t.flexible->RestoreState("track", archive);
  EXPECT_NEAR(t.flexible->state().t, 30 * 1e-4, 1e-15);
  for (int n = 0; n < 30; ++n) t.flexible->Step(&vehicle, &x);
  EXPECT_GT(u_straight.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((t.flexible->state().u - u_straight).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((t.flexible->state().u_dot - v_straight).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace ferro::cosim
