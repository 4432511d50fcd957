// Each element type of the CalculiX deck writer, through ccx 2.20, against a closed form:
// a cantilever in a skew orientation on an elastic root (6-DOF spring to ground in the beam
// frame) under the six tip loads; the same under gravity (every node, not only the tip); a chain
// beam–spring–beam whose joint spring has rigid offsets. The closed forms include the springs'
// compliances, so every spring DOF and every beam stiffness term shows up in the answer.
// docs/calculix.md explains the ccx representation; this file proves the writer + ccx path.
//
// Tolerances (relative to the largest displacement or rotation of the case):
// - kRefinedTol: the two-pass readback holds ≈ 14 significant digits (two passes of 7 printed
//   digits); ccx's U1 with κ = 1e15-scaled shear stiffness deviates from Euler–Bernoulli by
//   Φ ≈ 1e-15; the double-precision solves of these small systems lose at most a few digits.
//   1e-10 leaves a margin of 1e3 over the ≈ 1e-13 seen and is 5e3 below the 7-digit print limit,
//   so it cannot pass without the refinement.
// - kPrintTol: the single-pass .dat value has 7 significant digits (e13.6): rounding ≤ 5e-7 of
//   each value; 1e-6 of the case's maximum.
// FERRO_TOL_SCALE multiplies both (0 prints the true residuals and fails).

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../common/calculix_required.h"
#include "../common/tolerance.h"

#include "common/error.h"
#include "fem/mesh.h"
#include "calculix/calculix_deck.h"

namespace ferro::calculix {
namespace {

namespace fs = std::filesystem;

using test::TolScale;
constexpr double kRefinedTol = 1e-10;
constexpr double kPrintTol = 1e-6;

#define SKIP_WITHOUT_CCX()    \
  do {                        \
    FERRO_REQUIRE_CALCULIX(); \
  } while (0)

fs::path WorkDir(const std::string& name) {
  const fs::path dir = fs::path(FERRO_BINARY_DIR) / "calculix" / "elements" / name;
  fs::create_directories(dir);
  return dir;
}

/* Rail UIC60 (U1 torsion by ν' alone) and the sleeper end section (ν' would be 82.6 > 0.5:
   U1 torsion plus a negative correction spring). */
fem::BeamSection RailSection() {
  fem::BeamSection s;
  s.E = 200e9;
  s.G = 79.3e9;
  s.A = 7.686e-3;
  s.Iy = 0.03055e-3;
  s.Iz = 0.00513e-3;
  s.J = 0.04240e-3;
  s.density = 7806.0;
  s.name = "UIC60";
  return s;
}
fem::BeamSection SleeperEndSection() {
  fem::BeamSection s;
  s.E = 65e9;
  s.G = 2.4e9;
  s.A = 70.3030e-3;
  s.Iy = 0.9824e-3;
  s.Iz = 1.3170e-3;
  s.J = 0.3723e-3;
  s.density = 2400.0;
  s.name = "sleeper_end";
  return s;
}

/* The beam frame of fem/mesh.h, for the closed forms. */
Mat3 Frame(const Vec3& axis, const Vec3& z_ref) {
  const Vec3 ex = axis.normalized();
  const Vec3 ez = (z_ref - z_ref.dot(ex) * ex).normalized();
  Mat3 R;
  R << ex, ez.cross(ex), ez;
  return R;
}

/* Root spring stiffnesses in the beam frame (kx, ky, kz, krx, kry, krz): all distinct so that
   a swapped axis shows. */
Vec6 RootStiffness() {
  Vec6 k;
  k << 3.1e8, 1.7e8, 2.3e8, 4.1e7, 5.3e7, 6.7e7;
  return k;
}

struct Cantilever {
  fem::Mesh mesh;
  Mat3 R;      // beam frame
  double L{};  // length
  int tip{};
};

/* A cantilever of n elements along a skew axis, node 0 on the root spring. */
Cantilever MakeCantilever(const fem::BeamSection& section, double L, int n) {
  Cantilever c;
  const Vec3 axis = Vec3(1.0, 2.0, 0.5).normalized();
  const Vec3 z_ref = Vec3::UnitZ();
  c.R = Frame(axis, z_ref);
  c.L = L;
  c.tip = n;
  c.mesh.beam_sections.push_back(section);
  for (int i = 0; i <= n; ++i) {
    c.mesh.node_p_W.push_back(Vec3(0.3, -0.2, 1.0) + axis * (L * i / n));
    c.mesh.node_role.push_back(fem::NodeRole::kOther);
  }
  for (int i = 0; i < n; ++i) {
    fem::BeamElement b;
    b.n1 = fem::NodeIndex{i};
    b.n2 = fem::NodeIndex{i + 1};
    b.section = 0;
    b.z_ref_W = z_ref;
    c.mesh.beams.push_back(b);
  }
  fem::SpringElement root;
  root.n1 = fem::NodeIndex{0};
  root.n2 = fem::kGround;
  root.R_WS = c.R;
  root.stiffness = RootStiffness();
  c.mesh.springs.push_back(root);
  return c;
}

/* Writes, runs (refined) and returns u; also the first-pass values. */
VecX RunCcx(const fem::Mesh& mesh, const VecX& f, const std::optional<Vec3>& g, const std::string& name,
            VecX* first_pass = nullptr) {
  const fs::path deck = WorkDir(name) / (name + ".inp");
  WriteCalculixDeck(mesh, f, g, deck.string());
  VecX u;
  std::string message;
  CalculixRunReport report;
  EXPECT_TRUE(RunCalculix(deck.string(), &u, &message, {}, &report)) << message;
  if (first_pass != nullptr) *first_pass = report.u_first_pass;
  return u;
}

/* Tip displacement (local frame: u, θ) of the cantilever on the root spring for a tip load
   (force f_L, moment m_L in the beam frame). */
Vec6 TipClosedForm(const fem::BeamSection& s, double L, const Vec3& f, const Vec3& m) {
  const Vec6 k = RootStiffness();
  Vec6 r = Vec6::Zero();
  // Axial and torsion.
  r[0] = f.x() * (L / (s.E * s.A) + 1.0 / k[0]);
  r[3] = m.x() * (L / (s.G * s.J) + 1.0 / k[3]);
  // Lx–Ly plane (Iz; θz = dv/dx): force f.y and moment m.z at the tip; root moment about Lz
  // is f.y·L + m.z, root shear f.y.
  {
    const double EI = s.E * s.Iz;
    const double theta0 = (f.y() * L + m.z()) / k[5];
    r[1] = f.y() / k[1] + theta0 * L + f.y() * L * L * L / (3 * EI) + m.z() * L * L / (2 * EI);
    r[5] = theta0 + f.y() * L * L / (2 * EI) + m.z() * L / EI;
  }
  // Lx–Lz plane (Iy; θy = −dw/dx): force f.z and moment m.y; root moment about Ly is
  // −f.z·L + m.y.
  {
    const double EI = s.E * s.Iy;
    const double theta0 = (-f.z() * L + m.y()) / k[4];
    r[2] = f.z() / k[2] - theta0 * L + f.z() * L * L * L / (3 * EI) - m.y() * L * L / (2 * EI);
    r[4] = theta0 - f.z() * L * L / (2 * EI) + m.y() * L / EI;
  }
  return r;
}

class CantileverTest : public ::testing::TestWithParam<int> {};

TEST_P(CantileverTest, SkewCantileverOnElasticRootMatchesEulerBernoulliInAllSixModes) {
  SKIP_WITHOUT_CCX();
  const fem::BeamSection s = GetParam() == 0 ? RailSection() : SleeperEndSection();
  const double L = GetParam() == 0 ? 2.0 : 1.2;
  const Cantilever c = MakeCantilever(s, L, 4);
  const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (int mode = 0; mode < 6; ++mode) {
    SCOPED_TRACE(names[mode]);
    Vec6 load_L = Vec6::Zero();
    load_L[mode] = mode < 3 ? 1.0e4 : 2.0e3;
    VecX f = VecX::Zero(c.mesh.num_dofs());
    f.segment<3>(6 * c.tip) = c.R * load_L.head<3>();
    f.segment<3>(6 * c.tip + 3) = c.R * load_L.tail<3>();
    VecX u1;
    const VecX u = RunCcx(c.mesh, f, std::nullopt,
                          fmt::format("cantilever_{}_{}", GetParam() == 0 ? "rail" : "sleeper", names[mode]), &u1);
    ASSERT_EQ(u.size(), c.mesh.num_dofs());
    const Vec6 exact = TipClosedForm(s, L, load_L.head<3>(), load_L.tail<3>());
    Vec6 got;
    got << c.R.transpose() * u.segment<3>(6 * c.tip), c.R.transpose() * u.segment<3>(6 * c.tip + 3);
    Vec6 first;
    first << c.R.transpose() * u1.segment<3>(6 * c.tip), c.R.transpose() * u1.segment<3>(6 * c.tip + 3);
    // Translations and rotations separately, each relative to its own largest value.
    for (int part = 0; part < 2; ++part) {
      const double scale = std::max(exact.segment<3>(3 * part).cwiseAbs().maxCoeff(), 1e-300);
      if (exact.segment<3>(3 * part).cwiseAbs().maxCoeff() == 0.0) continue;
      const double err = (got - exact).segment<3>(3 * part).cwiseAbs().maxCoeff() / scale;
      const double err1 = (first - exact).segment<3>(3 * part).cwiseAbs().maxCoeff() / scale;
      EXPECT_LE(err, kRefinedTol * TolScale())
          << (part == 0 ? "translation" : "rotation") << " exact " << exact.transpose() << "\n got " << got.transpose();
      EXPECT_LE(err1, kPrintTol * TolScale()) << "first pass";
      if (part == 0) RecordProperty(fmt::format("rel_err_{}", names[mode]), fmt::format("{:.2e}", err));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RailAndSleeperSections, CantileverTest, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return p.param == 0 ? "Rail" : "SleeperWithTorsionSpring";
                         });

TEST(CalculixElements, GravityOnSkewCantileverMatchesUniformLoadClosedFormAtEveryNode) {
  SKIP_WITHOUT_CCX();
  const fem::BeamSection s = RailSection();
  const double L = 3.0;
  const int n = 6;
  const Cantilever c = MakeCantilever(s, L, n);
  const Vec3 g(0.0, 0.0, -9.81);
  const VecX u = RunCcx(c.mesh, VecX::Zero(c.mesh.num_dofs()), g, "gravity_cantilever");
  ASSERT_EQ(u.size(), c.mesh.num_dofs());
  // Line load in the beam frame (Ly is horizontal, so q has no Ly part).
  const Vec3 q = c.R.transpose() * (s.density * s.A * g);
  const Vec6 k = RootStiffness();
  const double EI = s.E * s.Iy;
  double max_err = 0.0;
  double scale = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = L * i / n;
    // Root reactions: axial q.x·L, shear q.z·L, moment about Ly −q.z·L²/2.
    const double theta0 = -q.z() * L * L / 2.0 / k[4];
    Vec6 exact = Vec6::Zero();
    exact[0] = q.x() * L / k[0] + q.x() * (L * x - 0.5 * x * x) / (s.E * s.A);
    exact[2] = q.z() * L / k[2] - theta0 * x + q.z() * x * x * (6 * L * L - 4 * L * x + x * x) / (24 * EI);
    exact[4] = theta0 - q.z() * (3 * L * L * x - 3 * L * x * x + x * x * x) / (6 * EI);
    Vec6 got;
    got << c.R.transpose() * u.segment<3>(6 * i), c.R.transpose() * u.segment<3>(6 * i + 3);
    max_err = std::max(max_err, (got - exact).head<3>().cwiseAbs().maxCoeff());
    scale = std::max(scale, exact.head<3>().cwiseAbs().maxCoeff());
    EXPECT_LE((got - exact).tail<3>().cwiseAbs().maxCoeff(),
              kRefinedTol * TolScale() * std::abs(-q.z() * L * L * L / (6 * EI) + theta0))
        << "node " << i << " rotation";
  }
  EXPECT_LE(max_err / scale, kRefinedTol * TolScale());
  RecordProperty("rel_err", fmt::format("{:.2e}", max_err / scale));
}

/* Chain: root spring — beam 1 (nodes 0..n1) — joint spring with rigid offsets — beam 2 (nodes
   n1+1..), collinear on a skew axis; the joint spring acts at the point midway between the
   two beam ends (offset1 = +c·axis from the end of beam 1, offset2 = −c·axis from the start of
   beam 2). Statically determinate: the tip displacement is the sum of the compliances along
   the chain times the lever arms. */
TEST(CalculixElements, NodeToNodeSpringWithRigidOffsetsMatchesSeriesChainClosedForm) {
  SKIP_WITHOUT_CCX();
  const fem::BeamSection s = RailSection();
  const double L1 = 1.5, L2 = 0.8, c = 0.05;
  const int n1 = 3, n2 = 2;
  Cantilever chain = MakeCantilever(s, L1, n1);
  fem::Mesh& mesh = chain.mesh;
  const Vec3 axis = chain.R.col(0);
  const Vec3 start2 = mesh.node_p_W.back() + 2 * c * axis;
  for (int i = 0; i <= n2; ++i) {
    mesh.node_p_W.push_back(start2 + axis * (L2 * i / n2));
    mesh.node_role.push_back(fem::NodeRole::kOther);
  }
  for (int i = 0; i < n2; ++i) {
    fem::BeamElement b;
    b.n1 = fem::NodeIndex{n1 + 1 + i};
    b.n2 = fem::NodeIndex{n1 + 2 + i};
    b.section = 0;
    b.z_ref_W = Vec3::UnitZ();
    mesh.beams.push_back(b);
  }
  Vec6 kj;
  kj << 2.9e7, 1.1e7, 1.3e7, 3.7e6, 4.3e6, 5.9e6;
  fem::SpringElement joint;
  joint.n1 = fem::NodeIndex{n1};
  joint.n2 = fem::NodeIndex{n1 + 1};
  joint.R_WS = chain.R;
  joint.stiffness = kj;
  joint.offset1_W = c * axis;
  joint.offset2_W = -c * axis;
  mesh.springs.push_back(joint);
  const int tip = n1 + 1 + n2;
  const double x_tip = L1 + 2 * c + L2;
  const double x_s = L1 + c;
  const Vec6 k = RootStiffness();
  const char* names[4] = {"Fx", "Fy", "Fz", "Mx"};
  for (int mode = 0; mode < 4; ++mode) {
    SCOPED_TRACE(names[mode]);
    const double P = 1.0e4;
    Vec6 load_L = Vec6::Zero();
    load_L[mode < 3 ? mode : 3] = P;
    VecX f = VecX::Zero(mesh.num_dofs());
    f.segment<3>(6 * tip) = chain.R * load_L.head<3>();
    f.segment<3>(6 * tip + 3) = chain.R * load_L.tail<3>();
    const VecX u = RunCcx(mesh, f, std::nullopt, fmt::format("chain_{}", names[mode]));
    ASSERT_EQ(u.size(), mesh.num_dofs());
    Vec6 exact = Vec6::Zero();
    if (mode == 0) {
      exact[0] = P * (1 / k[0] + L1 / (s.E * s.A) + 1 / kj[0] + L2 / (s.E * s.A));
    } else if (mode == 3) {
      exact[3] = P * (1 / k[3] + L1 / (s.G * s.J) + 1 / kj[3] + L2 / (s.G * s.J));
    } else {
      // Transverse force P: bending moment P·(x_tip − x) along the chain.
      const bool y = mode == 1;
      const double EI = s.E * (y ? s.Iz : s.Iy);
      const double kt_root = k[mode], kr_root = k[y ? 5 : 4];
      const double kt_joint = kj[mode], kr_joint = kj[y ? 5 : 4];
      const double a = x_tip - L1;  // distance from the end of beam 1 to the tip
      const double d = P * (1 / kt_root + x_tip * x_tip / kr_root + (std::pow(x_tip, 3) - std::pow(a, 3)) / (3 * EI) +
                            1 / kt_joint + std::pow(x_tip - x_s, 2) / kr_joint + std::pow(L2, 3) / (3 * EI));
      const double t =
          P * (x_tip / kr_root + (x_tip * x_tip - a * a) / (2 * EI) + (x_tip - x_s) / kr_joint + L2 * L2 / (2 * EI));
      exact[mode] = d;
      exact[y ? 5 : 4] = y ? t : -t;
    }
    Vec6 got;
    got << chain.R.transpose() * u.segment<3>(6 * tip), chain.R.transpose() * u.segment<3>(6 * tip + 3);
    const double scale = exact.cwiseAbs().maxCoeff();
    const double err = (got - exact).cwiseAbs().maxCoeff() / scale;
    EXPECT_LE(err, kRefinedTol * TolScale()) << "exact " << exact.transpose() << "\n got " << got.transpose();
    RecordProperty(fmt::format("rel_err_{}", names[mode]), fmt::format("{:.2e}", err));
  }
}

/* The deck respects ccx's input traps: every real field ≤ 20 characters (Fortran f20.0) and
   with a decimal point in *SPRING constants; no spring element on a rotational DOF (ccx 2.20
   ignores those silently); U1 general sections with I12 = I22 = 0. */
TEST(CalculixDeckWriter, DeckAvoidsTheCcxInputTraps) {
  const Cantilever c = MakeCantilever(SleeperEndSection(), 1.0 / 3.0, 3);
  fem::Mesh mesh = c.mesh;
  mesh.springs[0].offset1_W = Vec3(1.0 / 3.0, -2.0 / 7.0, 1e-17);
  VecX f = VecX::Zero(mesh.num_dofs());
  f[6 * c.tip + 2] = -1.0 / 3.0 * 1e5;
  const fs::path deck = WorkDir("traps") / "traps.inp";
  WriteCalculixDeck(mesh, f, Vec3(0, 0, -9.81), deck.string());
  std::ifstream in(deck);
  std::string line, card;
  int spring_lines = 0;  // data lines since the last card
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind("**", 0) == 0) continue;
    if (line[0] == '*') {
      card = line.substr(0, line.find(','));
      spring_lines = 0;
      continue;
    }
    std::stringstream ls(line);
    std::string field;
    while (std::getline(ls, field, ',')) EXPECT_LE(field.size(), 20u) << "field '" << field << "' in " << line;
    if (card == "*BEAM SECTION") {
      ++spring_lines;
      if (spring_lines == 1) {
        // A, I11, I12, I22, kappa: only the I11 plane is used (U1's I22 plane is wrong in 2.20).
        std::vector<std::string> fields;
        std::stringstream section_line(line);
        while (std::getline(section_line, field, ',')) fields.push_back(field);
        ASSERT_EQ(fields.size(), 5u) << line;
        EXPECT_EQ(fields[2], "0.") << line;
        EXPECT_EQ(fields[3], "0.") << line;
      }
    }
    if (card == "*SPRING") {
      ++spring_lines;
      if (spring_lines == 1) {
        // DOF line: translations only.
        EXPECT_EQ(line.find_first_of("456"), std::string::npos) << "spring on a rotational DOF: " << line;
      } else {
        EXPECT_NE(line.find('.'), std::string::npos) << "spring constant without a decimal point: " << line;
      }
    }
    EXPECT_LE(line.size(), 132u);
  }
}

TEST(CalculixDeckWriter, RejectsInputsItCannotRepresent) {
  Cantilever c = MakeCantilever(RailSection(), 1.0, 2);
  const std::string path = (WorkDir("reject") / "reject.inp").string();
  EXPECT_THROW(WriteCalculixDeck(c.mesh, VecX::Zero(5), std::nullopt, path), Error);
  fem::Mesh bad = c.mesh;
  bad.springs[0].R_WS(0, 0) = 2.0;
  EXPECT_THROW(WriteCalculixDeck(bad, VecX::Zero(bad.num_dofs()), std::nullopt, path), Error);
  bad = c.mesh;
  bad.beam_sections[0].J = 0.0;
  EXPECT_THROW(WriteCalculixDeck(bad, VecX::Zero(bad.num_dofs()), std::nullopt, path), Error);
}

TEST(CalculixRunner, ReportsAMissingExecutableAndAForeignDeck) {
  const Cantilever c = MakeCantilever(RailSection(), 1.0, 2);
  const fs::path dir = WorkDir("runner");
  const std::string path = (dir / "runner.inp").string();
  WriteCalculixDeck(c.mesh, VecX::Zero(c.mesh.num_dofs()), std::nullopt, path);
  VecX u;
  std::string message;
  CalculixRunOptions options;
  options.ccx = "/nonexistent/ccx";
  EXPECT_FALSE(RunCalculix(path, &u, &message, options));
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
  const std::string foreign = (dir / "foreign.inp").string();
  std::ofstream(foreign) << "*NODE\n1,0.,0.,0.\n";
  EXPECT_FALSE(RunCalculix(foreign, &u, &message));
  EXPECT_NE(message.find("not a deck written by WriteCalculixDeck"), std::string::npos) << message;
}

TEST(CalculixRunner, ReportsCcxErrorsWithTheirText) {
  SKIP_WITHOUT_CCX();
  const Cantilever c = MakeCantilever(RailSection(), 1.0, 2);
  const fs::path dir = WorkDir("ccx_error");
  const std::string path = (dir / "ccx_error.inp").string();
  WriteCalculixDeck(c.mesh, VecX::Zero(c.mesh.num_dofs()), std::nullopt, path);
  // Break the deck the way a careless edit would: a Poisson ratio ccx refuses.
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const size_t p = text.find("*ELASTIC\n");
  ASSERT_NE(p, std::string::npos);
  const size_t comma = text.find(',', p);
  text.replace(comma + 1, text.find('\n', comma) - comma - 1, "0.7");
  std::ofstream(path) << text;
  VecX u;
  std::string message;
  EXPECT_FALSE(RunCalculix(path, &u, &message));
  EXPECT_NE(message.find("Poisson"), std::string::npos) << message;
}

}  // namespace
}  // namespace ferro::calculix
