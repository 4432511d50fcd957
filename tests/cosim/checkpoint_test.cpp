// Checkpoints of a vehicle–track run (cosim/cosimulation.h RunCheckpoints): a run continued from
// a checkpoint must repeat, bit for bit, what the run that wrote it did afterwards — on rigid
// track (with and without rail bodies) and on the flexible FE track; and writing checkpoints (a
// restart of the vehicle integrator at each) may change a run only within the integrator's
// tolerance.

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "cosim_test_models.h"

namespace ferro::cosim {
namespace {

using test::FlexibleWheelsetModel;
using test::FreeWheelsetModel;

/* Every frame's time, wheelset outputs, wheel loads and the whole multibody state; its records
   are its state (saved and restored with the checkpoints, as a result writer's must be). */
class FrameRecorder final : public RunObserver {
 public:
  std::vector<double> t, y, yaw, q, rail_z, state;
  bool OnFrame(const RunFrame& f) override {
    t.push_back(f.t);
    y.push_back((*f.wheelsets)[0].y);
    yaw.push_back((*f.wheelsets)[0].yaw);
    q.push_back((*f.wheels)[0].Q);
    rail_z.push_back(f.coupling->rail(0).d_T.z());
    const multibody::State& s = *f.vehicle->state;
    state.insert(state.end(), s.q.data(), s.q.data() + s.q.size());
    state.insert(state.end(), s.v.data(), s.v.data() + s.v.size());
    return true;
  }
  void SaveState(const std::string& prefix, StateArchive* a) const override {
    for (const char* key : kColumns) a->PutDoubleList(prefix + key, Column(key));
  }
  void RestoreState(const std::string& prefix, const StateArchive& a) override {
    for (const char* key : kColumns) Column(key) = a.DoubleList(prefix + key);
  }

 private:
  static constexpr const char* kColumns[] = {"t", "y", "yaw", "q", "rail_z", "state"};
  std::vector<double>& Column(const std::string& key) {
    return key == "t" ? t : key == "y" ? y : key == "yaw" ? yaw : key == "q" ? q : key == "rail_z" ? rail_z : state;
  }
  const std::vector<double>& Column(const std::string& key) const {
    return const_cast<FrameRecorder*>(this)->Column(key);
  }
};

struct Checkpointed {
  RunOutcome outcome;
  FrameRecorder frames;
  std::vector<StateArchive> checkpoints;
};

Checkpointed RunWithCheckpoints(const CoupledModel& m, TrackFlexibility track, double every) {
  Checkpointed r;
  RunCheckpoints c;
  c.every = every;
  c.write = [&r](StateArchive* a) { r.checkpoints.push_back(*a); };
  r.outcome = RunInProcess(m, DefaultRunParameters(m.run), track, &r.frames, &c);
  return r;
}

Checkpointed Resume(const CoupledModel& m, TrackFlexibility track, double every, const StateArchive& from) {
  Checkpointed r;
  RunCheckpoints c;
  c.every = every;
  c.write = [&r](StateArchive* a) { r.checkpoints.push_back(*a); };
  c.resume_from = &from;
  r.outcome = RunInProcess(m, DefaultRunParameters(m.run), track, &r.frames, &c);
  return r;
}

/* The resumed run's records equal the uninterrupted run's bit for bit (the records before the
   checkpoint come back from it), and so do its counts. */
void ExpectIdentical(const Checkpointed& full, const Checkpointed& resumed) {
  ASSERT_TRUE(full.outcome.completed) << full.outcome.failure;
  ASSERT_TRUE(resumed.outcome.completed) << resumed.outcome.failure;
  EXPECT_EQ(resumed.outcome.steps, full.outcome.steps);
  EXPECT_EQ(resumed.outcome.track_iterations, full.outcome.track_iterations);
  EXPECT_EQ(resumed.outcome.vehicle_rhs, full.outcome.vehicle_rhs);
  EXPECT_EQ(resumed.outcome.t_end, full.outcome.t_end);
  EXPECT_EQ(resumed.frames.t, full.frames.t);
  EXPECT_EQ(resumed.frames.y, full.frames.y);
  EXPECT_EQ(resumed.frames.yaw, full.frames.yaw);
  EXPECT_EQ(resumed.frames.q, full.frames.q);
  EXPECT_EQ(resumed.frames.rail_z, full.frames.rail_z);
  EXPECT_EQ(resumed.frames.state, full.frames.state);
}

TEST(Checkpoints, RigidTrackRunResumedFromEachCheckpointRepeatsTheUninterruptedRun) {
  // A hunting wheelset (S1002 on 60E1) on rails carried by rail bodies (their states integrated
  // with the vehicle's).
  CoupledModel m = FreeWheelsetModel(test::S1002Setup(), 1500.0, 20.0, 0.9);
  ASSERT_TRUE(m.run.rail_body.enabled);
  const Checkpointed full = RunWithCheckpoints(m, TrackFlexibility::kRigid, 0.25);
  ASSERT_EQ(full.checkpoints.size(), 3u);  // at 0.25, 0.5, 0.75 s
  ASSERT_GT(full.checkpoints[0].Doubles("vehicle.aux").size(), 0u);
  EXPECT_NEAR(CheckpointTime(full.checkpoints[0]), 0.25, 1e-9);
  for (size_t i = 0; i < full.checkpoints.size(); ++i) {
    SCOPED_TRACE(CheckpointTime(full.checkpoints[i]));
    const Checkpointed resumed = Resume(m, TrackFlexibility::kRigid, 0.25, full.checkpoints[i]);
    ExpectIdentical(full, resumed);
    // It writes the later checkpoints again, the same (but for the wall time they record).
    ASSERT_EQ(resumed.checkpoints.size(), full.checkpoints.size() - 1 - i);
    if (resumed.checkpoints.empty()) continue;
    auto again = resumed.checkpoints.back().numbers(), first = full.checkpoints.back().numbers();
    again.erase("run.wall_seconds");
    first.erase("run.wall_seconds");
    EXPECT_EQ(again, first);
  }
}

TEST(Checkpoints, RigidTrackWithoutRailBodiesResumesIdentically) {
  CoupledModel m = FlexibleWheelsetModel(test::ConeSetup(), 1500.0, 10.0, 0.3, 48.0, 1.0, 1e-4);
  m.run.rail_body.enabled = false;
  const Checkpointed full = RunWithCheckpoints(m, TrackFlexibility::kRigid, 0.1);
  ASSERT_EQ(full.checkpoints.size(), 2u);
  EXPECT_EQ(full.checkpoints[0].Doubles("vehicle.aux").size(), 0u);
  ExpectIdentical(full, Resume(m, TrackFlexibility::kRigid, 0.1, full.checkpoints[0]));
}

TEST(Checkpoints, FlexibleTrackRunResumesIdentically) {
  // The FE track (whole), the vehicle integrator stopping at every exchange, the iterations'
  // load history: all of it must come back.
  const CoupledModel m = FlexibleWheelsetModel(test::ConeSetup(), 1500.0, 10.0, 0.06, 48.0, 1.0, 1e-4);
  const Checkpointed full = RunWithCheckpoints(m, TrackFlexibility::kFlexible, 0.02);
  ASSERT_EQ(full.checkpoints.size(), 2u);
  EXPECT_GT(full.checkpoints[0].Doubles("track.u").size(), 1000u);
  ExpectIdentical(full, Resume(m, TrackFlexibility::kFlexible, 0.02, full.checkpoints[1]));
}

TEST(Checkpoints, ACheckpointOfAnotherModelIsRefusedWithTheKey) {
  const CoupledModel m = FlexibleWheelsetModel(test::ConeSetup(), 1500.0, 10.0, 0.04, 48.0, 1.0, 1e-4);
  const Checkpointed full = RunWithCheckpoints(m, TrackFlexibility::kFlexible, 0.02);
  ASSERT_EQ(full.checkpoints.size(), 1u);
  // The same model run on rigid track writes a checkpoint without the FE track: a flexible run
  // must refuse to continue from it, saying why.
  const Checkpointed rigid = RunWithCheckpoints(m, TrackFlexibility::kRigid, 0.02);
  ASSERT_EQ(rigid.checkpoints.size(), 1u);
  try {
    Resume(m, TrackFlexibility::kFlexible, 0.02, rigid.checkpoints[0]);
    FAIL() << "a rigid-track checkpoint resumed a flexible run";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("written by a run on rigid track; this run is on flexible track"),
              std::string::npos)
        << e.what();
  }
  // A checkpoint whose track state has another size (another track model) names the value.
  StateArchive other = full.checkpoints[0];
  other.PutDoubles("track.u", other.Doubles("track.u").data(), 10);
  try {
    Resume(m, TrackFlexibility::kFlexible, 0.02, other);
    FAIL() << "a checkpoint of another track model was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'track.u' holds 10 values"), std::string::npos) << e.what();
  }
}

TEST(Checkpoints, WritingCheckpointsChangesARunOnlyWithinTheIntegratorTolerance) {
  // Each checkpoint restarts CVODE's multistep history (order 1, a new first step): the solution
  // after it differs from the run without restarts by the local errors CVODE allows, of the order
  // of rtol × |y| + atol (rtol 1e-7, atol 1e-9 m here), grown by the hunting motion's dynamics
  // over the rest of the run; measured 1.4e-9 m on a 5 mm oscillation. Bounded at 10 atol.
  CoupledModel m = FreeWheelsetModel(test::S1002Setup(), 1500.0, 20.0, 0.9);
  const Checkpointed with = RunWithCheckpoints(m, TrackFlexibility::kRigid, 0.1);
  FrameRecorder without;
  const RunOutcome plain = RunInProcess(m, DefaultRunParameters(m.run), TrackFlexibility::kRigid, &without);
  ASSERT_TRUE(plain.completed);
  std::printf("  RHS evaluations: %ld with the restarts, %ld without (%+.2f %%)\n", with.outcome.vehicle_rhs,
              plain.vehicle_rhs, 100.0 * (static_cast<double>(with.outcome.vehicle_rhs) / plain.vehicle_rhs - 1.0));
  ASSERT_EQ(with.frames.t, without.t);
  double worst = 0.0, amplitude = 0.0;
  for (size_t i = 0; i < without.y.size(); ++i) {
    worst = std::max(worst, std::abs(with.frames.y[i] - without.y[i]));
    amplitude = std::max(amplitude, std::abs(without.y[i]));
  }
  std::printf("  8 checkpoints (restarts) in 0.9 s: max |Δy| = %.3e m on max |y| = %.3e m\n", worst, amplitude);
  EXPECT_GT(worst, 0.0);  // the restarts are real
  EXPECT_LT(worst, 10.0 * m.run.vehicle_atol);
}

}  // namespace
}  // namespace ferro::cosim
