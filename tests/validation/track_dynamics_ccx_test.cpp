/// @file CalculiX (ccx 2.20) direct integration of Ferro's track, compared channel by channel
/// (docs/sections/validation_track_dynamics_ccx.md; writer: calculix/calculix_dynamic_deck.h).
///
/// 1. The U1 trap (kept as evidence): the U1 beams of the static cross-check cannot be used in a
///    ccx *FREQUENCY or *DYNAMIC step. *FREQUENCY stops in e_c3d_u1 ("no dynamic or buckling
///    calculation for this type of element"); *DYNAMIC (with or without DIRECT) stops in
///    resultsmech_u1 ("no initial strains allowed for this user element", exit 201): dynamics.f
///    forces iperturb = 2 and nener = 1, hence ikin = 1, which resultsmech_u1 rejects. If a future
///    ccx accepts the decks, these tests fail as a reminder.
/// 2. The route that works: beams and springs as exact "deformation mode" springs on auxiliary
///    nodes tied by *EQUATION, lumped *MASS on plain nodes (rotations carried by a second node
///    per mesh node), *DYNAMIC,DIRECT,ALPHA=0. (Newmark average acceleration). Checked: the modes
///    rebuild Ferro's K; a torsional oscillator against the closed-form Newmark recurrence with
///    ω = √(k/J); the 30 m paper track under a wheel pair at 90 km/h against Ferro's integrator
///    with the same lumped M, β = 1/4, γ = 1/2, Δt, no damping, start at rest, no gravity.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../common/calculix_required.h"
#include "../common/tolerance.h"
#include "../track/paper_validation_spec.h"
#include "fem/assembly.h"
#include "calculix/calculix_dynamic_deck.h"
#include "track/moving_loads.h"
#include "track/track_dynamics.h"
#include "track/track_model.h"

namespace {

namespace fs = std::filesystem;

/* A two-element U1 cantilever (the section of our rail) with the given analysis step. */
std::string Deck(const std::string& step) {
  return "*NODE\n1,0.,0.,0.\n2,1.,0.,0.\n3,2.,0.,0.\n"
         "*USER ELEMENT,TYPE=U1,INTEGRATION POINTS=2,MAXDOF=6,NODES=2\n"
         "*ELEMENT,TYPE=U1,ELSET=EB\n1,1,2\n2,2,3\n"
         "*MATERIAL,NAME=STEEL\n*ELASTIC\n200.e9,0.29\n*DENSITY\n7806.\n"
         "*BEAM SECTION,ELSET=EB,MATERIAL=STEEL,SECTION=GENERAL\n7.686e-3,5.13e-6,0.,3.055e-5,1.e8\n0.,1.,0.\n"
         "*BOUNDARY\n1,1,6\n*STEP\n" +
         step + "*NODE PRINT,NSET=Nall\nU\n*END STEP\n";
}

/* Runs ccx on the deck; returns its exit status and output. */
int RunCcx(const std::string& name, const std::string& deck, std::string* output) {
  const fs::path dir = fs::path(FERRO_BINARY_DIR) / "ccx_dynamic_evidence";
  fs::create_directories(dir);
  std::ofstream((dir / (name + ".inp")).string()) << deck;
  const std::string cmd = "cd '" + dir.string() + "' && ccx -i " + name + " > " + name + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in((dir / (name + ".log")).string());
  std::ostringstream s;
  s << in.rdbuf();
  *output = s.str();
  return status;
}

TEST(CalculixTrackDynamics, U1HasNoMassMatrixSoFrequencyStops) {
  FERRO_REQUIRE_CALCULIX();
  std::string out;
  const int status = RunCcx("u1_frequency", Deck("*FREQUENCY\n3\n"), &out);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("no dynamic or buckling"), std::string::npos) << out;
}

TEST(CalculixTrackDynamics, U1DirectIntegrationStops) {
  FERRO_REQUIRE_CALCULIX();
  for (const std::string step : {"*DYNAMIC,DIRECT\n1.e-4,1.e-3\n", "*DYNAMIC\n1.e-4,1.e-3\n"}) {
    std::string out;
    const int status = RunCcx("u1_dynamic", Deck(step + "*CLOAD\n3,3,-1000.\n"), &out);
    EXPECT_NE(status, 0) << step;
    EXPECT_NE(out.find("no initial strains allowed"), std::string::npos) << step << out;
  }
}

/* ------------------------------------------------------------------------------------------ */
/* The working route.                                                                          */

using ferro::SparseMat;
using ferro::Vec3;
using ferro::Vec6;
using ferro::VecX;

/* The 30 m paper validation track, undamped, lumped mass. */
ferro::track::TrackModel PaperTrack(double length, bool lumped = true) {
  ferro::track::TrackSpec spec = ferro::track::testing::MakePaperValidationSpec(length, 0.5 * length);
  for (auto& [n, st] : spec.sleeper_types) st.pad.damping.setZero();
  for (auto& [n, f] : spec.foundation_types) f.support.damping.setZero();
  for (auto& [n, r] : spec.rail_types) r.section.rayleigh = {0.0, 0.0, {}};
  spec.dynamic_analysis.mass_matrix =
      lumped ? ferro::track::MassMatrixChoice::kLumped : ferro::track::MassMatrixChoice::kConsistent;
  ferro::Diagnostics diag;
  auto model = ferro::track::TrackModel::Build(spec, &diag);
  if (!model) throw std::runtime_error(diag.Format());
  return std::move(*model);
}

TEST(CalculixTrackDynamics, DeformationModesRebuildFerrosStiffness) {
  const ferro::track::TrackModel model = PaperTrack(30.0);
  const SparseMat& K = model.system().K;
  Eigen::MatrixXd dense = Eigen::MatrixXd(K);
  for (const ferro::calculix::CalculixMode& m : ferro::calculix::CalcCalculixModes(model.mesh()))
    for (const auto& [i, ci] : m.terms)
      for (const auto& [j, cj] : m.terms) dense(i, j) -= m.k * ci * cj;
  const double scale = Eigen::MatrixXd(K).cwiseAbs().maxCoeff();
  EXPECT_LT(dense.cwiseAbs().maxCoeff(), 1e-13 * scale * ferro::test::TolScale());
}

/* Runs Ferro's Newmark (average acceleration, no damping, at rest, f_const = 0) with the given
   loads; returns the (ux..θz) of the print nodes after each step. */
std::vector<VecX> RunFerro(const SparseMat& M, const SparseMat& K, const ferro::calculix::CalculixDynamicCase& c,
                           double* seconds) {
  ferro::track::IntegratorSpec spec;
  spec.time_step = c.dt;
  spec.tol_displacement = 1e-15;
  spec.tol_velocity = 1e-12;
  SparseMat D = K;
  for (int k = 0; k < D.nonZeros(); ++k) D.valuePtr()[k] = 0.0;
  const VecX zero = VecX::Zero(K.rows());
  const auto t0 = std::chrono::steady_clock::now();
  ferro::track::NewmarkIntegrator integ;
  integ.Initialize(M, D, K, zero, spec);
  integ.SetState(0.0, zero, zero, zero, c.loads[0]);
  std::vector<VecX> out;
  for (int k = 1; k <= c.num_steps; ++k) {
    const VecX& f = c.loads[static_cast<size_t>(k)];
    integ.Step([&f](double, const VecX&, const VecX&, VecX* y) { *y = f; });
    VecX row(6 * static_cast<int>(c.print_nodes.size()));
    for (size_t i = 0; i < c.print_nodes.size(); ++i)
      row.segment<6>(6 * static_cast<int>(i)) = integ.state().u.segment<6>(6 * c.print_nodes[i]);
    out.push_back(row);
  }
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

fs::path WorkDir() {
  const fs::path dir = fs::path(FERRO_BINARY_DIR) / "ccx_dynamic";
  fs::create_directories(dir);
  return dir;
}

TEST(CalculixTrackDynamics, TorsionalOscillatorFrequencyIsSqrtKOverJ) {
  FERRO_REQUIRE_CALCULIX();
  // One rail beam, 1 m, translations and bending rotations held by ground springs; opposite
  // moments ±M at its ends: φ = θx1 − θx0 obeys J φ̈ + 2(GJ_t/L) φ = 2M, J = ρ(Iy + Iz)L/2.
  ferro::fem::Mesh mesh;
  mesh.node_p_W = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  mesh.node_role = {ferro::fem::NodeRole::kOther, ferro::fem::NodeRole::kOther};
  ferro::fem::BeamSection s;
  s.E = 2e11;
  s.G = 8e10;
  s.A = 7.686e-3;
  s.Iy = 3.055e-5;
  s.Iz = 5.13e-6;
  s.J = 2.0e-6;
  s.density = 7806;
  mesh.beam_sections = {s};
  mesh.beams = {{ferro::fem::NodeIndex{0}, ferro::fem::NodeIndex{1}, 0, Vec3::UnitZ(), 0}};
  for (int n = 0; n < 2; ++n) {
    ferro::fem::SpringElement g;
    g.n1 = ferro::fem::NodeIndex{n};
    g.stiffness << 1e9, 1e9, 1e9, 0.0, 1e8, 1e8;
    mesh.springs.push_back(g);
  }
  const double J = 0.5 * s.density * (s.Iy + s.Iz) * 1.0;
  const double k = 2.0 * s.G * s.J / 1.0;
  const double omega = std::sqrt(k / J);
  const double h = 2.0 * M_PI / omega / 40.0;  // 40 steps per period
  ferro::calculix::CalculixDynamicCase c;
  c.dt = h;
  c.num_steps = 200;
  c.print_nodes = {0, 1};
  const double M0 = 1000.0;
  for (int i = 0; i <= c.num_steps; ++i) {
    VecX f = VecX::Zero(12);
    const double r = std::min(1.0, i / 2.0);  // ramp over two steps, f(0) = 0
    f[3] = -r * M0;
    f[9] = r * M0;
    c.loads.push_back(f);
  }
  const std::string deck = (WorkDir() / "torsion.inp").string();
  ferro::calculix::WriteCalculixDynamicDeck(mesh, c, deck);
  ferro::calculix::CalculixDynamicResult res;
  std::string msg;
  ASSERT_TRUE(ferro::calculix::RunCalculixDynamic(deck, c, &res, &msg)) << msg;
  // Closed form of the discrete system: the scalar average-acceleration recurrence.
  double u = 0, v = 0, a = 0, peak = 0, max_err = 0;
  for (int i = 1; i <= c.num_steps; ++i) {
    const double f = 2.0 * c.loads[static_cast<size_t>(i)][9];
    const double ut = u + h * v + 0.25 * h * h * a, vt = v + 0.5 * h * a;
    a = (f - k * ut) / (J + 0.25 * h * h * k);
    u = ut + 0.25 * h * h * a;
    v = vt + 0.5 * h * a;
    const double phi = res.u[static_cast<size_t>(i - 1)][9] - res.u[static_cast<size_t>(i - 1)][3];
    peak = std::max(peak, std::abs(u));
    max_err = std::max(max_err, std::abs(phi - u));
  }
  std::printf(
      "torsional oscillator: omega = %.6g rad/s, peak phi = %.6e rad, max |ccx - recurrence| = %.2e (rel %.2e)\n",
      omega, peak, max_err, max_err / peak);
  EXPECT_LT(max_err, 2e-6 * peak * ferro::test::TolScale());
}

TEST(CalculixTrackDynamics, PaperTrackMovingWheelPairMatchesFerroChannelByChannel) {
  FERRO_REQUIRE_CALCULIX();
  const double length = 30.0, s0 = 14.0, speed = 25.0;  // 90 km/h
  const ferro::track::TrackModel model = PaperTrack(length);
  ferro::track::DynamicAnalysisSpec dyn;
  ferro::track::testing::AddMovingWheelPair(&dyn, s0);
  const ferro::track::MovingLoadSet loads(model, dyn.moving_loads, speed);
  ferro::calculix::CalculixDynamicCase c;
  c.dt = 1e-4;
  c.num_steps = 500;  // 0.05 s, 1.25 m of travel
  const double t_ramp = 2e-3;
  for (int k = 0; k <= c.num_steps; ++k) {
    const double t = k * c.dt;
    VecX f = VecX::Zero(model.mesh().num_dofs());
    loads.AddForces(t, &f);
    f *= std::min(1.0, t / t_ramp);
    c.loads.push_back(f);
  }
  // Channels: left-rail nodes on the load path, the left rail 2 m ahead, two sleeper seats.
  std::vector<std::string> names;
  const auto& rn = model.rail_nodes(ferro::track::RailSide::kLeft);
  const auto& rs = model.rail_node_s(ferro::track::RailSide::kLeft);
  for (double s : {s0, s0 + 0.4, s0 + 0.8, s0 + 1.2, s0 + 3.0}) {
    size_t best = 0;
    for (size_t i = 0; i < rs.size(); ++i)
      if (std::abs(rs[i] - s) < std::abs(rs[best] - s)) best = i;
    c.print_nodes.push_back(rn[best].value);
    names.push_back("rail_left s=" + std::to_string(rs[best]));
  }
  for (double s : {s0 + 0.3, s0 + 0.9}) {
    const ferro::track::SleeperProbe probe(model, s);
    const auto& sl = model.sleepers()[static_cast<size_t>(probe.sleeper_index())];
    c.print_nodes.push_back(sl.seat_left.value);
    names.push_back("sleeper seat_left s=" + std::to_string(sl.s));
  }
  const std::string deck = (WorkDir() / "paper_track_30m.inp").string();
  ferro::calculix::WriteCalculixDynamicDeck(model.mesh(), c, deck);
  ferro::calculix::CalculixDynamicResult ccx;
  std::string msg;
  ASSERT_TRUE(ferro::calculix::RunCalculixDynamic(deck, c, &ccx, &msg)) << msg;
  double ferro_seconds = 0;
  const std::vector<VecX> ferro = RunFerro(model.system().M, model.system().K, c, &ferro_seconds);
  std::printf("nodes %d, steps %d: ccx %.2f s, Ferro %.3f s (factorisation included)\n", model.mesh().num_nodes(),
              c.num_steps, ccx.seconds, ferro_seconds);
  // Per channel: max |Δ| over the run relative to the channel's peak, for uz and θy; the
  // tolerance is 1e-5 (ccx prints 7 digits: ≤ 5e-7 of each value, see the docs).
  const double tol = 1e-5 * ferro::test::TolScale();
  double worst = 0;
  for (size_t i = 0; i < c.print_nodes.size(); ++i) {
    for (int comp : {2, 4}) {
      const int j = 6 * static_cast<int>(i) + comp;
      double peak = 0, err = 0;
      for (int k = 0; k < c.num_steps; ++k) {
        peak = std::max(peak, std::abs(ferro[static_cast<size_t>(k)][j]));
        err = std::max(err, std::abs(ferro[static_cast<size_t>(k)][j] - ccx.u[static_cast<size_t>(k)][j]));
      }
      std::printf("%-34s %s  peak %.6e  max|dFerro-ccx| %.2e  rel %.2e\n", names[i].c_str(), comp == 2 ? "uz" : "θy",
                  peak, err, err / peak);
      ASSERT_GT(peak, 0.0);
      EXPECT_LT(err, tol * peak) << names[i] << (comp == 2 ? " uz" : " θy");
      worst = std::max(worst, err / peak);
    }
  }
  std::printf("worst channel relative difference %.2e\n", worst);
  // The comparison sees the mass matrix: Ferro with the consistent M (same K, loads, scheme)
  // differs from the lumped run by far more than the tolerance.
  const ferro::track::TrackModel consistent = PaperTrack(length, false);
  double seconds = 0, worst_mass = 0;
  const std::vector<VecX> ferro_c = RunFerro(consistent.system().M, consistent.system().K, c, &seconds);
  for (size_t i = 0; i < c.print_nodes.size(); ++i)
    for (int comp : {2, 4}) {
      const int j = 6 * static_cast<int>(i) + comp;
      double peak = 0, err = 0;
      for (int k = 0; k < c.num_steps; ++k) {
        peak = std::max(peak, std::abs(ferro[static_cast<size_t>(k)][j]));
        err = std::max(err, std::abs(ferro[static_cast<size_t>(k)][j] - ferro_c[static_cast<size_t>(k)][j]));
      }
      worst_mass = std::max(worst_mass, err / peak);
    }
  std::printf("Ferro consistent vs lumped mass: worst channel relative difference %.2e\n", worst_mass);
  EXPECT_GT(worst_mass, 100.0 * 1e-5);
}

}  // namespace
