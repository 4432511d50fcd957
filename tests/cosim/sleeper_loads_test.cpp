// The track loads under the wheels of a flexible run (FlexibleTrack::CalcSleeperLoads, written to
// rails.csv and summary.json track_loading): on a straight track of vertical springs and rigid
// sleepers loaded statically over a sleeper, the rail-seat load of that sleeper against the
// smeared (Zimmermann) beam on elastic foundation, F = k_d w = Q a β / 2; the sleeper's
// foundation force against its own equilibrium (the two seat loads); the seat loads of all the
// sleepers against the loads; and the sleeper picked for a station between two sleepers.

#include <cmath>

#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "../track/paper_validation_spec.h"
#include "common/diagnostics.h"
#include "cosim/track_side.h"
#include "track/moving_loads.h"

namespace ferro::cosim {
namespace {

using test::TolScale;

struct Loaded {
  track::TrackModel model;
  std::unique_ptr<FlexibleTrack> track;
};

/* 30 m of UIC60 on sleepers every 0.6 m (at 0.3 + 0.6 i), pads 85 MN/m, 4 foundation springs of
   4.78 MN/m per sleeper, very stiff sleepers, no gravity; wheel loads q_left, q_right at s = 15.3 m
   (a sleeper), statically. */
Loaded LoadedTrack(double q_left, double q_right) {
  track::TrackSpec spec = track::testing::MakePaperValidationSpec(30.0, 15.3);
  spec.static_analysis.include_gravity = false;
  spec.static_loads.clear();
  track::SleeperTypeSpec& s1 = spec.sleeper_types["Sleeper1"];
  s1.pad.stiffness << 85e6, 85e6, 85e6, 1e3, 0.0, 0.0;
  for (auto* part :
       {&spec.sleeper_geometries["A"].start, &spec.sleeper_geometries["A"].middle, &spec.sleeper_geometries["A"].end})
    part->E *= 1e3;
  spec.foundation_types["Foundation1"].support.stiffness << 4783539.0, 4783539.0, 4783539.0, 1e3, 1e3, 1e3;
  Diagnostics d;
  std::optional<track::TrackModel> model = track::TrackModel::Build(spec, &d);
  EXPECT_TRUE(model.has_value()) << d.Format();
  Loaded out{std::move(*model), nullptr};
  track::IntegratorSpec integrator;
  integrator.time_step = 1e-4;
  out.track = std::make_unique<FlexibleTrack>(out.model, integrator, false, false, 0.0);
  ExchangeBuffers x;
  x.n_wheels = 2;
  for (int w = 0; w < 2; ++w) {
    x.stations[static_cast<size_t>(w)] = 15.3;
    RailLoad& l = x.loads[static_cast<size_t>(w)];
    l.count = 1;
    l.contacts[0].s = 15.3;
    l.contacts[0].f_T = Vec3(0.0, 0.0, -(w == 0 ? q_left : q_right));
  }
  out.track->InitializeStatic(x);
  return out;
}

TEST(SleeperLoads, RailSeatLoadOfTheSleeperUnderAWheelIsZimmermannsAndTheSleeperIsInEquilibrium) {
  const double Q = 100e3;
  const Loaded t = LoadedTrack(Q, Q);
  std::array<double, kMaxWheels> stations{};
  stations[0] = 15.3;         // over a sleeper (left wheel)
  stations[1] = 15.3;         // right wheel
  stations[2] = 15.3 + 0.25;  // nearer to 15.3 than to 15.9 (left rail)
  stations[3] = 15.3 + 0.35;  // nearer to 15.9 (right rail)
  std::array<SleeperLoad, kMaxWheels> loads{};
  t.track->CalcSleeperLoads(stations, 4, &loads);
  EXPECT_NEAR(loads[0].s, 15.3, 1e-9);
  EXPECT_NEAR(loads[2].s, 15.3, 1e-9);
  EXPECT_NEAR(loads[3].s, 15.9, 1e-9);
  // Zimmermann: support per seat k_d = pad in series with 2 foundation springs, k = k_d/a,
  // β = (k/4EI)^¼, seat load F = k_d w(0) = Q a β/2 (βa = 0.525 here). The smeared model's own
  // error for the deflection above a sleeper at this βa is 0.06–0.2 % (the track-types test
  // measures +2.6e-4 on the same track); the seat load, a point value of the same solution, is
  // held to the same 3e-3.
  const double kd = 1.0 / (1.0 / 85e6 + 1.0 / (2.0 * 4783539.0)), a = 0.6, EI = 200e9 * 0.03055e-3;
  const double beta = std::pow(kd / a / (4.0 * EI), 0.25);
  const double zimmermann = Q * a * beta / 2.0;
  for (int w = 0; w < 2; ++w) {
    std::printf("[ sleeper loads ] wheel %d: seat %.1f N, Zimmermann %.1f N (%+.2e), foundation %.1f N\n", w,
                loads[static_cast<size_t>(w)].pad_vertical, zimmermann,
                loads[static_cast<size_t>(w)].pad_vertical / zimmermann - 1.0,
                loads[static_cast<size_t>(w)].foundation);
    EXPECT_NEAR(loads[static_cast<size_t>(w)].pad_vertical / zimmermann, 1.0, 3e-3 * TolScale());
    EXPECT_NEAR(loads[static_cast<size_t>(w)].pad_lateral, 0.0, 1e-6 * Q);
  }
  // The sleeper's statics: the ground carries its two seat loads (no gravity, no inertia).
  EXPECT_NEAR(loads[0].foundation / (loads[0].pad_vertical + loads[1].pad_vertical), 1.0, 1e-9 * TolScale());
}

TEST(SleeperLoads, EachWheelReadsThePadUnderItsOwnRail) {
  // 100 kN on the left rail, 60 kN on the right: the seat loads differ by rail; over all the
  // sleepers (each probed here on its own) the seat loads of each rail carry that rail's load.
  const Loaded t = LoadedTrack(100e3, 60e3);
  std::array<double, kMaxWheels> stations{};
  stations[0] = stations[1] = 15.3;
  std::array<SleeperLoad, kMaxWheels> loads{};
  t.track->CalcSleeperLoads(stations, 2, &loads);
  const VecX zero = VecX::Zero(t.track->state().u.size());
  double left = 0.0, right = 0.0;
  for (const track::SleeperInfo& sl : t.model.sleepers()) {
    const track::SleeperForces f = track::SleeperProbe(t.model, sl.s).Calc(t.track->state().u, zero);
    left += f.pad_left_W.z();
    right += f.pad_right_W.z();
  }
  EXPECT_NEAR(left / 100e3, 1.0, 1e-9 * TolScale());
  EXPECT_NEAR(right / 60e3, 1.0, 1e-9 * TolScale());
  EXPECT_GT(loads[0].pad_vertical, 1.4 * loads[1].pad_vertical);
  const track::SleeperForces at = track::SleeperProbe(t.model, 15.3).Calc(t.track->state().u, zero);
  EXPECT_DOUBLE_EQ(loads[0].pad_vertical, at.pad_left_W.z());
  EXPECT_DOUBLE_EQ(loads[1].pad_vertical, at.pad_right_W.z());
}

}  // namespace
}  // namespace ferro::cosim
