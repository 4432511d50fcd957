/// @file Checks of the two shipped vehicles (docs/vehicles.md), read through the real model
/// reader: examples/alfa-pendular (a Pendolino-class trailer car with the paper's structure,
/// docs/vehicles.md §1) and examples/manchester-vehicle1 (Manchester benchmark vehicle 1
/// [Iwnicki 1998], docs/vehicles.md §2). For each: the structure (bodies, joints, element types), the exact masses
/// of the documented table, a full-rank constraint Jacobian, and, with the wheelsets held by
/// fixed joints to the ground (added here to the compiled model), the static equilibrium (design
/// heights, wheel reactions = weight, axle loads), the carbody bounce and sway frequencies and
/// the damped bounce decay rate of free-decay simulations against hand-built lumped models of
/// the same stiffnesses and dampers, and the bogie's yaw stiffness (the traction rods must not
/// lock it).

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "io/mbs_model_file.h"
#include "multibody/mbs_simulator.h"

namespace ferro::io {
namespace {

namespace mb = ferro::multibody;
constexpr double kG = 9.81;

/* The documented data of one vehicle (docs/vehicles.md §1, §2): what the files must contain. */
struct VehicleData {
  const char* file;
  int bodies, revolute, fixed;
  int bushings, spring_dampers, series_springs, bump_stops;
  double m_car, m_pivot, m_frame, m_ws, m_box;  // kg; m_pivot = 0 if there is no pivot body
  double total_mass;                            // kg, the table's total
  double z_car, z_frame, z_sec;                 // m, design heights (cm, cm, secondary springs)
  double z_pivot;                               // m, pivot cm (if any)
  double ixx_car, ixx_pivot;                    // kg m^2
  /* Suspension totals of the whole car (hand model). */
  double kz_secondary;    // N/m, sum over all secondary springs
  double kz_primary;      // N/m, sum over all primary springs
  double ky_secondary;    // N/m, sum over all secondary springs
  double kzyy_secondary;  // N m/rad, sum of kz y^2 over the secondary springs (roll)
  double krx_secondary;   // N m/rad, sum of roll stiffnesses (anti-roll bars)
  double yaw_frame;       // N m/rad, yaw stiffness of one frame, carbody and wheelsets held
  double cz_secondary;    // N s/m, sum of the secondary vertical damping
  double cz_primary;      // N s/m, sum of the primary vertical damping
};

/* Pivot traction rods of the Alfa car: rubber 20e6, rod 1e9, rubber 20e6 N/m in series. */
constexpr double kAlfaRod = 1.0 / (2.0 / 20e6 + 1.0 / 1e9);

/* Alfa Pendular-class trailer car: 8 secondary springs (kz 0.22e6, ky 0.11e6 at y = ±1.0),
   16 primary springs (kz 0.5e6). */
const VehicleData kAlfa{
    "alfa-pendular/vehicle.yaml", 17, 8, 2, 40, 20, 20, 2, 32400, 300, 3200, 1400, 120, 45960, 1.55, 0.60, 0.80, 0.60,
    47300, 20, 8 * 0.22e6, 16 * 0.50e6, 8 * 0.11e6, 8 * 0.22e6 * 1.0, 0.0,
    /* yaw: Σ kx y² + ky x² of the 4 secondary springs at (±0.25, ±1.0), and per
                           axlebox (4) the two coil springs at (1.35 ± 0.18, 1.0), the two axlebox
                           traction rods (kx = kAlfaRod at y = 1.0) and their lateral bushings (1.5e6
                           at x = 1.23). Nothing from the pivot rods: they lie on the centre line. */
    4 * (0.11e6 * 1.0 + 0.11e6 * 0.0625) +
        4 * (2 * 0.12e6 * 1.0 + 0.12e6 * (1.53 * 1.53 + 1.17 * 1.17) + 2 * kAlfaRod * 1.0 + 2 * 1.5e6 * 1.23 * 1.23),
    /* vertical dampers: 4 secondary × 20e3, 8 primary × 6e3 */
    4 * 20e3, 8 * 6e3};
/* Manchester vehicle 1: one secondary spring per side (kz 430e3, ky 160e3 at y = ±1.0), two
   anti-roll bars (940e3 N m/rad), 8 axleboxes with kz 1.22e6. */
const VehicleData kManchester{
    "manchester-vehicle1/vehicle.yaml", 15, 8, 0, 22, 0, 0, 2, 32000, 0, 2615, 1613, 100, 44482, 1.8, 0.6, 0.8275, 0.0,
    56800, 0, 4 * 430e3, 8 * 1.22e6, 4 * 160e3, 4 * 430e3 * 1.0, 2 * 940e3,
    /* yaw: secondary kx y² and k_yaw of the 2 sides; the 8 primary halves
                                 (kx/2, ky/2) at (±1.28 ± 0.1, ±1.0). */
    2 * 160e3 * 1.0 + 2 * 10.5e3 + 8 * (31.391e6 / 2) * 1.0 + (3.884e6 / 2) * 4 * (1.38 * 1.38 + 1.18 * 1.18),
    /* cz: 4 sides × 20e3 (secondary), 8 axleboxes × 4e3 (primary) */
    4 * 20e3, 8 * 4e3};

const char* const kWheelsets[] = {"bogie_front.wheelset_front", "bogie_front.wheelset_rear",
                                  "bogie_rear.wheelset_front", "bogie_rear.wheelset_rear"};
const char* const kFrames[] = {"bogie_front.frame", "bogie_rear.frame"};

MbsSpec Load(const VehicleData& v) {
  Diagnostics d;
  MbsSpec spec = LoadMbsModel(std::string(FERRO_EXAMPLES_DIR) + "/" + v.file, {}, &d);
  EXPECT_FALSE(d.has_errors()) << d.Format();
  return spec;
}

int Body(const mb::Model& m, const std::string& name) {
  const int b = m.BodyByName(name);
  EXPECT_GE(b, 0) << name;
  return b;
}

/* Welds `name` to the ground where it stands in `s` (a test support, not part of the vehicle). */
void Hold(mb::Model* m, const mb::State& s, const std::string& name) {
  const int b = Body(*m, name);
  mb::Joint j;
  j.name = "test_hold_" + name;
  j.type = mb::JointType::kFixed;
  j.body_i = mb::kGround;
  j.body_j = mb::BodyIndex{b};
  j.frame_i.p_BF = mb::Position(s.q, j.body_j);
  j.frame_i.R_BF = mb::RotationFromEulerParameters(mb::EulerParameters(s.q, j.body_j));
  m->joints.push_back(j);
  m->Finalize();
}

/* Undamped model: free decay then shows the natural frequencies of the stiffness alone. */
void RemoveDamping(mb::Model* m) {
  for (auto& e : m->elements) {
    e.damping = 0.0;
    e.damping6.setZero();
    e.damping_table = mb::Table{};
  }
}

double Z(const mb::State& s, int b) { return mb::Position(s.q, mb::BodyIndex{b}).z(); }

/* Period from the zero crossings of x(t) − x_ref (linear interpolation between samples). */
double PeriodFromCrossings(const std::vector<double>& t, const std::vector<double>& x, double x_ref) {
  std::vector<double> tc;
  for (size_t k = 1; k < x.size(); ++k) {
    const double a = x[k - 1] - x_ref, b = x[k] - x_ref;
    if ((a < 0.0) != (b < 0.0)) tc.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  if (tc.size() < 3) return 0.0;
  return 2.0 * (tc.back() - tc.front()) / static_cast<double>(tc.size() - 1);
}

/* Runs the model from `s0` for t_end and returns the period of p_WB[axis] (axis 0, 1, 2 = x, y, z)
   of `body`. */
double FreeDecayPeriod(const mb::Model& m, const mb::State& s0, mb::BodyIndex body, int axis, double x_ref,
                       double t_end) {
  mb::SimulationConfig cfg;
  cfg.t_end = t_end;
  cfg.output_step = 1e-3;
  cfg.relative_tolerance = 1e-9;
  cfg.absolute_tolerance = 1e-11;
  mb::Simulator sim(m, cfg);
  std::vector<double> t, x;
  sim.Run(s0, [&](const mb::OutputSample& o) {
    t.push_back(o.state->t);
    x.push_back(mb::Position(o.state->q, body)[axis]);
    return true;
  });
  return PeriodFromCrossings(t, x, x_ref);
}

/* The lowest mode of K φ = ω² M φ (2 × 2), ω in rad/s and its shape. */
void LowestMode(const Eigen::Matrix2d& K, const Eigen::Matrix2d& M, double* omega, Eigen::Vector2d* shape) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(K, M);
  *omega = std::sqrt(es.eigenvalues()[0]);
  *shape = es.eigenvectors().col(0);
}

class Vehicles : public ::testing::TestWithParam<const VehicleData*> {};

TEST_P(Vehicles, StructureMatchesTheDocumentedModel) {
  const VehicleData& v = *GetParam();
  const MbsSpec spec = Load(v);
  const mb::Model& m = spec.model;
  EXPECT_EQ(m.num_bodies(), v.bodies);
  int revolute = 0, fixed = 0, other = 0;
  for (const auto& j : m.joints) {
    if (j.type == mb::JointType::kRevolute)
      ++revolute;
    else if (j.type == mb::JointType::kFixed)
      ++fixed;
    else
      ++other;
  }
  EXPECT_EQ(revolute, v.revolute);
  EXPECT_EQ(fixed, v.fixed);
  EXPECT_EQ(other, 0);
  int n[4] = {0, 0, 0, 0};
  for (const auto& e : m.elements) {
    if (e.type == mb::ForceType::kBushing) ++n[0];
    if (e.type == mb::ForceType::kSpringDamper) ++n[1];
    if (e.type == mb::ForceType::kSeriesSpring) ++n[2];
    if (e.type == mb::ForceType::kBumpStop) ++n[3];
    /* No element may tie the vehicle to the ground: the wheel-rail contact carries it. */
    EXPECT_FALSE(e.body_i.is_ground() || e.body_j.is_ground()) << e.name;
  }
  EXPECT_EQ(n[0], v.bushings);
  EXPECT_EQ(n[1], v.spring_dampers);
  EXPECT_EQ(n[2], v.series_springs);
  EXPECT_EQ(n[3], v.bump_stops);
  for (const auto& j : m.joints) EXPECT_FALSE(j.body_i.is_ground() || j.body_j.is_ground()) << j.name;

  /* Wheelsets: cm on the axle at z = r0, body y along the axle, each held by two revolute
     bearings about y. */
  for (const char* w : kWheelsets) {
    const int b = Body(m, w);
    if (b < 0) continue;
    int bearings = 0;
    for (const auto& j : m.joints) {
      if (j.type != mb::JointType::kRevolute || j.body_j.value != b) continue;
      ++bearings;
      EXPECT_NEAR(std::abs(j.frame_j.R_BF.col(2).y()), 1.0, 1e-12) << j.name;
    }
    EXPECT_EQ(bearings, 2) << w;
    const Mat3 R = mb::RotationFromEulerParameters(mb::EulerParameters(spec.initial.q, mb::BodyIndex{b}));
    EXPECT_NEAR((R - Mat3::Identity()).norm(), 0.0, 1e-12) << w;
  }

  /* Full-rank constraint Jacobian: no redundant joint. */
  Diagnostics d;
  EXPECT_TRUE(mb::CheckConstraintRank(m, spec.initial, &d)) << d.Format();
  EXPECT_EQ(m.num_constraints(), 5 * v.revolute + 6 * v.fixed);
}

TEST_P(Vehicles, MassesAreTheDocumentedTable) {
  const VehicleData& v = *GetParam();
  const MbsSpec spec = Load(v);
  const mb::Model& m = spec.model;
  double total = 0.0;
  for (const auto& b : m.bodies) total += b.mass;
  /* Exact: the files hold the table's numbers. */
  EXPECT_EQ(total, v.total_mass);
  EXPECT_EQ(v.m_car + 2 * v.m_pivot + 2 * (v.m_frame + 2 * v.m_ws + 4 * v.m_box), v.total_mass);
  EXPECT_EQ(m.bodies[static_cast<size_t>(Body(m, "carbody"))].mass, v.m_car);
  for (const char* f : kFrames) EXPECT_EQ(m.bodies[static_cast<size_t>(Body(m, f))].mass, v.m_frame);
  for (const char* w : kWheelsets) EXPECT_EQ(m.bodies[static_cast<size_t>(Body(m, w))].mass, v.m_ws);
  if (v.m_pivot > 0.0) {
    EXPECT_EQ(m.bodies[static_cast<size_t>(Body(m, "pivot_front"))].mass, v.m_pivot);
    EXPECT_EQ(m.bodies[static_cast<size_t>(Body(m, "pivot_rear"))].mass, v.m_pivot);
  }
}

/* Wheelsets held at their design position: the car must rest at its design heights (the spring
   preloads were computed by hand from the masses), the ground must carry the whole weight, and
   each axle the hand value (m_sprung/4 + m_frame/2 + 2 m_box + m_ws) g. */
TEST_P(Vehicles, StaticEquilibriumOnHeldWheelsets) {
  const VehicleData& v = *GetParam();
  MbsSpec spec = Load(v);
  mb::Model& m = spec.model;
  for (const char* w : kWheelsets) Hold(&m, spec.initial, w);
  Diagnostics d;
  ASSERT_TRUE(mb::CheckConstraintRank(m, spec.initial, &d)) << d.Format();
  mb::State s = spec.initial;
  const int car = Body(m, "carbody");
  mb::Position(s.q, mb::BodyIndex{car}).z() -= 0.01;  // start 10 mm low, so that the solve has work to do
  mb::AssembleConfiguration(m, &s);
  const mb::StaticResult r = mb::SolveStaticEquilibrium(m, nullptr, mb::StaticConfig{}, &s);
  ASSERT_TRUE(r.converged) << r.residual;
  /* Preloads written with 12 digits: the rest position is the design one up to the solver's
     tolerance (nm); 0.1 mm is far inside the "few mm" asked for, and a 1 % error in any sprung
     mass moves the carbody by > 1.5 mm. */
  constexpr double kHeightTol = 1e-4;  // m
  EXPECT_NEAR(Z(s, car), v.z_car, kHeightTol * ferro::test::TolScale());
  for (const char* f : kFrames) EXPECT_NEAR(Z(s, Body(m, f)), v.z_frame, kHeightTol * ferro::test::TolScale()) << f;

  mb::Workspace ws = m.MakeWorkspace();
  mb::CalcAccelerations(m, s, nullptr, &ws);
  std::vector<mb::JointReaction> reactions;
  mb::CalcJointReactions(m, s, ws, &reactions);
  const double m_sprung = v.m_car + 2 * v.m_pivot;
  const double axle_hand = (m_sprung / 4 + v.m_frame / 2 + 2 * v.m_box + v.m_ws) * kG;
  double sum = 0.0;
  /* Statics: the reactions balance the weights to the solver's residual (≤ 1e-6 relative). */
  constexpr double kForceRelTol = 1e-6;
  for (size_t k = 0; k < m.joints.size(); ++k) {
    if (m.joints[k].name.rfind("test_hold_", 0) != 0) continue;
    const double fz = reactions[k].f_W.z();
    sum += fz;
    EXPECT_NEAR(fz, axle_hand, kForceRelTol * axle_hand * ferro::test::TolScale()) << m.joints[k].name;
  }
  EXPECT_NEAR(sum, v.total_mass * kG, kForceRelTol * v.total_mass * kG * ferro::test::TolScale());
}

/* The initial state with the car body (and the pivots, where the model has them) raised by
   `z_car` and the bogie frames by `z_frames`, then assembled. */
mb::State DisplacedInBounceMode(const mb::Model& m, const mb::State& initial, double z_car, double z_frames) {
  mb::State s = initial;
  for (const auto& name : {"carbody", "pivot_front", "pivot_rear"}) {
    const int b = m.BodyByName(name);
    if (b >= 0) mb::Position(s.q, mb::BodyIndex{b}).z() += z_car;
  }
  for (const char* f : kFrames) mb::Position(s.q, mb::BodyIndex{Body(m, f)}).z() += z_frames;
  mb::AssembleConfiguration(m, &s);
  return s;
}

/* Carbody bounce, wheelsets held, undamped: two masses (sprung mass on the secondary springs,
   the two frames on the primary springs), K = [[K2, −K2], [−K2, K1 + K2]],
   M = diag(m_sprung, 2 m_frame). Started in the hand model's lowest mode shape; the period is
   measured from the zero crossings of the carbody height. */
TEST_P(Vehicles, BounceFrequencyMatchesTheTwoMassHandModel) {
  const VehicleData& v = *GetParam();
  MbsSpec spec = Load(v);
  mb::Model& m = spec.model;
  for (const char* w : kWheelsets) Hold(&m, spec.initial, w);
  RemoveDamping(&m);
  const double m_sprung = v.m_car + 2 * v.m_pivot;
  Eigen::Matrix2d K, M;
  K << v.kz_secondary, -v.kz_secondary, -v.kz_secondary, v.kz_primary + v.kz_secondary;
  M << m_sprung, 0, 0, 2 * v.m_frame;
  double omega = 0.0;
  Eigen::Vector2d shape;
  LowestMode(K, M, &omega, &shape);
  const double f_hand = omega / (2 * std::numbers::pi);
  const double amp = 0.005 / shape[0];  // 5 mm at the carbody
  const mb::State s = DisplacedInBounceMode(m, spec.initial, amp * shape[0], amp * shape[1]);
  const int car = Body(m, "carbody");
  const double period = FreeDecayPeriod(m, s, mb::BodyIndex{car}, 2, v.z_car, 4.5 / f_hand);
  ASSERT_GT(period, 0.0);
  const double f_sim = 1.0 / period;
  /* The hand model is the exact linearisation when the secondary and primary springs are the
     only vertical stiffness (rods and dampers are horizontal or removed); what is left is the
     geometric non-linearity at 5 mm (~1e-4) and the crossing interpolation at 1 ms (< 1e-4). */
  constexpr double kRelTol = 2e-3;
  EXPECT_NEAR(f_sim, f_hand, kRelTol * f_hand * ferro::test::TolScale())
      << "hand " << f_hand << " Hz, simulated " << f_sim << " Hz";
  std::printf("[ %s ] bounce: hand %.5f Hz, free decay %.5f Hz, error %+.3e\n", v.file, f_hand, f_sim,
              f_sim / f_hand - 1);
}

/* Damped carbody bounce, wheelsets held, all dampers in: the decay rate σ of the lower mode of
   the two-mass hand model with C = [[C2, −C2], [−C2, C1 + C2]] (state-space eigenvalue
   λ = −σ ± i ω_d), against the slope of ln|extremum| vs time of the simulated carbody height
   (extrema by parabolic interpolation, after 0.6 s when the upper mode has died out). */
TEST_P(Vehicles, BounceDecayRateMatchesTheDampedTwoMassHandModel) {
  const VehicleData& v = *GetParam();
  MbsSpec spec = Load(v);
  mb::Model& m = spec.model;
  for (const char* w : kWheelsets) Hold(&m, spec.initial, w);
  const double m_sprung = v.m_car + 2 * v.m_pivot;
  Eigen::Matrix2d K, C, M;
  K << v.kz_secondary, -v.kz_secondary, -v.kz_secondary, v.kz_primary + v.kz_secondary;
  C << v.cz_secondary, -v.cz_secondary, -v.cz_secondary, v.cz_primary + v.cz_secondary;
  M << m_sprung, 0, 0, 2 * v.m_frame;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -M.inverse() * K;
  A.bottomRightCorner<2, 2>() = -M.inverse() * C;
  const Eigen::Vector4cd lambda = Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues();
  int low = 0;
  for (int k = 1; k < 4; ++k)
    if (std::abs(lambda[k]) < std::abs(lambda[low])) low = k;
  const double sigma_hand = -lambda[low].real();
  const double zeta_hand = sigma_hand / std::abs(lambda[low]);
  double omega = 0.0;
  Eigen::Vector2d shape;
  LowestMode(K, M, &omega, &shape);
  const double amp = 0.005 / shape[0];
  const mb::State s = DisplacedInBounceMode(m, spec.initial, amp * shape[0], amp * shape[1]);
  const int car = Body(m, "carbody");
  mb::SimulationConfig cfg;
  cfg.t_end = 4.0;
  cfg.output_step = 1e-3;
  cfg.relative_tolerance = 1e-9;
  cfg.absolute_tolerance = 1e-11;
  mb::Simulator sim(m, cfg);
  std::vector<double> x;
  sim.Run(s, [&](const mb::OutputSample& o) {
    x.push_back(mb::Position(o.state->q, mb::BodyIndex{car}).z() - v.z_car);
    return true;
  });
  /* Least-squares line through (t_k, ln|x_k|) of the extrema after 0.6 s. */
  double st = 0, sl = 0, stt = 0, stl = 0;
  int n = 0;
  for (size_t k = 601; k + 1 < x.size(); ++k) {
    if (!((x[k] > x[k - 1] && x[k] >= x[k + 1]) || (x[k] < x[k - 1] && x[k] <= x[k + 1]))) continue;
    const double a = 0.5 * (x[k + 1] - 2 * x[k] + x[k - 1]), b = 0.5 * (x[k + 1] - x[k - 1]);
    const double u = -b / (2 * a);  // vertex offset in samples
    const double t = (static_cast<double>(k) + u) * cfg.output_step;
    const double l = std::log(std::abs(x[k] + b * u + a * u * u));
    st += t;
    sl += l;
    stt += t * t;
    stl += t * l;
    ++n;
  }
  ASSERT_GE(n, 4);
  const double sigma_sim = -(n * stl - st * sl) / (n * stt - st * st);
  /* Linear viscous dampers along the motion: the hand model is again the exact linearisation;
     1 % covers the rest of the upper mode (its σ is 4–5 × larger, its start amplitude small). */
  constexpr double kRelTol = 1e-2;
  EXPECT_NEAR(sigma_sim, sigma_hand, kRelTol * sigma_hand * ferro::test::TolScale());
  std::printf("[ %s ] damped bounce: hand sigma %.5f 1/s (zeta %.4f), free decay sigma %.5f 1/s, error %+.3e\n", v.file,
              sigma_hand, zeta_hand, sigma_sim, sigma_sim / sigma_hand - 1);
}

/* Carbody lower sway (lateral + roll), wheelsets and frames held, undamped: the sprung body
   (carbody and pivots, cm at height z_g, roll inertia I about it) on the secondary springs at
   height z_sec, h = z_g − z_sec: energy ½ Ky (y + h φ)² + ½ (Σ kz y_i² + Σ k_rx − W h) φ²
   (−W h: the springs' preload below the cm). */
TEST_P(Vehicles, SwayFrequencyMatchesTheLateralRollHandModel) {
  const VehicleData& v = *GetParam();
  MbsSpec spec = Load(v);
  mb::Model& m = spec.model;
  for (const char* w : kWheelsets) Hold(&m, spec.initial, w);
  for (const char* f : kFrames) Hold(&m, spec.initial, f);
  RemoveDamping(&m);
  const double ms = v.m_car + 2 * v.m_pivot;
  const double zg = (v.m_car * v.z_car + 2 * v.m_pivot * v.z_pivot) / ms;
  const double I = v.ixx_car + v.m_car * (v.z_car - zg) * (v.z_car - zg) +
                   2 * (v.ixx_pivot + v.m_pivot * (v.z_pivot - zg) * (v.z_pivot - zg));
  const double h = zg - v.z_sec;
  Eigen::Matrix2d K, M;
  K << v.ky_secondary, v.ky_secondary * h, v.ky_secondary * h,
      v.ky_secondary * h * h + v.kzyy_secondary + v.krx_secondary - ms * kG * h;
  M << ms, 0, 0, I;
  double omega = 0.0;
  Eigen::Vector2d shape;
  LowestMode(K, M, &omega, &shape);
  const double f_hand = omega / (2 * std::numbers::pi);
  /* Displace the sprung body rigidly: lateral y at z_g and roll φ about the x axis through z_g. */
  const double amp = 0.005 / shape[0];
  const double y0 = amp * shape[0], phi = amp * shape[1];
  const Mat3 R = Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
  mb::State s = spec.initial;
  for (const auto& name : {"carbody", "pivot_front", "pivot_rear"}) {
    const int b = m.BodyByName(name);
    if (b < 0) continue;
    const mb::BodyIndex body{b};
    const Vec3 p = mb::Position(s.q, body);
    const Vec3 c(p.x(), 0.0, zg);
    mb::Position(s.q, body) = c + R * (p - c) + Vec3(0, y0, 0);
    mb::EulerParameters(s.q, body) = mb::EulerParametersFromRotation(R);
  }
  mb::AssembleConfiguration(m, &s);
  const int car = Body(m, "carbody");
  const double period = FreeDecayPeriod(m, s, mb::BodyIndex{car}, 1, 0.0, 4.5 / f_hand);
  ASSERT_GT(period, 0.0);
  const double f_sim = 1.0 / period;
  /* As for bounce: an exact linearisation (rods perpendicular to the motion, stops not reached,
     dampers removed) up to the 5 mm non-linearity and the crossing interpolation. */
  constexpr double kRelTol = 2e-3;
  EXPECT_NEAR(f_sim, f_hand, kRelTol * f_hand * ferro::test::TolScale())
      << "hand " << f_hand << " Hz, simulated " << f_sim << " Hz";
  std::printf("[ %s ] sway: hand %.5f Hz, free decay %.5f Hz, error %+.3e\n", v.file, f_hand, f_sim,
              f_sim / f_hand - 1);
}

/* Yaw of a bogie frame under the carbody, carbody and wheelsets held: the restoring moment of
   a small yaw ψ about the frame's vertical axis must be the hand sum of the springs' k d² — in
   particular the traction rods between the pivot and the frame must add nothing (they would
   lock the bogie's yaw if they were parallel rods off the centre line: 2 k b², 1.8e6 N m/rad for
   the Alfa rods at b = 0.3 m). */
TEST_P(Vehicles, BogieYawStiffnessIsTheSuspensionsOnlyNoLockByTheTractionRods) {
  const VehicleData& v = *GetParam();
  MbsSpec spec = Load(v);
  mb::Model& m = spec.model;
  for (const char* w : kWheelsets) Hold(&m, spec.initial, w);
  Hold(&m, spec.initial, "carbody");
  mb::State s = spec.initial;
  const int f = Body(m, kFrames[0]);
  constexpr double kPsi = 1e-6;  // rad: linear range
  const Mat3 R = Eigen::AngleAxisd(kPsi, Vec3::UnitZ()).toRotationMatrix();
  mb::EulerParameters(s.q, mb::BodyIndex{f}) = mb::EulerParametersFromRotation(R);
  mb::Workspace ws = m.MakeWorkspace();
  mb::CalcKinematics(m, s, &ws);
  mb::CalcAppliedForces(m, s, nullptr, &ws);
  const double k_sim = -ws.h[6 * f + 5] / kPsi;  // yaw moment on the frame (body z ≈ world z)
  /* Central-difference-free linearisation at ψ = 1e-6: second-order terms ~1e-6 relative. */
  constexpr double kRelTol = 1e-5;
  EXPECT_NEAR(k_sim, v.yaw_frame, kRelTol * v.yaw_frame * ferro::test::TolScale());
  std::printf("[ %s ] bogie yaw stiffness: hand %.6e, model %.6e N m/rad, error %+.2e\n", v.file, v.yaw_frame, k_sim,
              k_sim / v.yaw_frame - 1);
}

INSTANTIATE_TEST_SUITE_P(Examples, Vehicles, ::testing::Values(&kAlfa, &kManchester),
                         [](const ::testing::TestParamInfo<const VehicleData*>& i) {
                           return std::string(i.param == &kAlfa ? "AlfaPendular" : "ManchesterVehicle1");
                         });

}  // namespace
}  // namespace ferro::io
