// The vehicle code's half of the coupling (cosim/vehicle_side.h): its right-hand-side contact
// forces are a function of the state alone between two accepted outputs. Guards against the
// contact search's warm start (or the impact-velocity memory) being carried from one trial
// state of the integrator to the next: the forces then depend on the order of the trials, and
// in flange contact CVODE's error test fell to ~1e-7 s steps (docs/performance.md, "Rigid
// track"). Checked to fail with the warm start carried over (the RHS memory not reset from the
// accepted one): the loads at the repeated state differ in their last digits.

#include <gtest/gtest.h>

#include "cosim/cosimulation.h"
#include "cosim/vehicle_side.h"
#include "cosim_test_models.h"
#include "multibody/state_layout.h"

namespace ferro::cosim {
namespace {

multibody::ExternalLoads ZeroLoads(int n) {
  multibody::ExternalLoads l;
  l.f_W.assign(static_cast<size_t>(n), Vec3::Zero());
  l.t_W.assign(static_cast<size_t>(n), Vec3::Zero());
  return l;
}

TEST(VehicleSide, RightHandSideForcesDependOnTheStateAloneBetweenOutputs) {
  const CoupledModel m = test::FreeWheelsetModel(test::S1002Setup(), 1500.0, 10.0, 1.0);
  const RunParameters p = DefaultRunParameters(m.run);
  const PreparedVehicle pv = PrepareVehicle(m, p);
  VehicleSide vehicle(m.vehicle, m.wheelsets, m.contact_geometry, m.contact_parameters, *m.reference, m.irregularities,
                      pv.wheel_loads);
  const multibody::State a = pv.initial;
  std::array<WheelsetOutput, kMaxWheelsets> ws{};
  std::array<WheelOutput, kMaxWheels> wheels{};
  vehicle.CalcOutputs(a, &ws, &wheels);  // the accepted state
  const int n = m.vehicle.num_bodies();
  multibody::ExternalLoads first = ZeroLoads(n), again = ZeroLoads(n), other = ZeroLoads(n);
  vehicle.AddContactForces(a, &first);
  // A trial state 0.3 mm to the left and 20 µm down: other contact points and penetrations,
  // close enough for the search to start from its solutions if it were carried over.
  multibody::State b = a;
  multibody::Position(b.q, multibody::BodyIndex(m.wheelsets[0])) += Vec3(0.0, 0.3e-3, -20e-6);
  vehicle.AddContactForces(b, &other);
  ASSERT_GT((other.f_W[0] - first.f_W[0]).norm(), 1.0) << "the trial state should load the wheelset differently";
  vehicle.AddContactForces(a, &again);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(again.f_W[static_cast<size_t>(i)], first.f_W[static_cast<size_t>(i)]) << "body " << i;
    EXPECT_EQ(again.t_W[static_cast<size_t>(i)], first.t_W[static_cast<size_t>(i)]) << "body " << i;
  }
}

}  // namespace
}  // namespace ferro::cosim
