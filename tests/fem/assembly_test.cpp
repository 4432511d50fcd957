/// @file Tests of the global sparse assembly (src/fem/assembly.h) against a dense reference
/// summed here from the element matrices, for a small mixed mesh: skew beams of two sections
/// (each with its own Rayleigh coefficients), node-to-node springs with offsets and springs to
/// ground. Also: the pattern and the element slot map, both damping modes, the gravity load,
/// and the error messages for invalid meshes.

#include "fem/assembly.h"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "../common/tolerance.h"
#include "common/error.h"
#include "fem/beam_element.h"
#include "fem/spring_element.h"

namespace ferro::fem {
namespace {

using test::TolScale;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Sparse and dense sums add the same element entries, possibly in a different order: each global
// entry is a sum of at most ~6 element entries, so a few ulps of the largest entry; 10 ε.
constexpr double kSumTol = 10 * kEps;

BeamSection Section(double E, double A, double Iy, double Iz, double rho, double a_m, double a_k) {
  BeamSection s;
  s.E = E;
  s.G = E / 2.6;
  s.A = A;
  s.Iy = Iy;
  s.Iz = Iz;
  s.J = 0.5 * (Iy + Iz);
  s.density = rho;
  s.rayleigh_mass = a_m;
  s.rayleigh_stiffness = a_k;
  return s;
}

SpringElement Spring(int n1, int n2, const Vec6& k, const Vec6& c, const Vec3& r1, const Vec3& r2, double angle) {
  SpringElement s;
  s.n1 = NodeIndex{n1};
  s.n2 = NodeIndex{n2};
  s.R_WS = Eigen::AngleAxisd(angle, Vec3(0.2, 0.5, -1.0).normalized()).toRotationMatrix();
  s.stiffness = k;
  s.damping = c;
  s.offset1_W = r1;
  s.offset2_W = r2;
  return s;
}

/* Six nodes: a skew rail-like chain 0–1–2–3, a branch 1–4, and node 5 held by springs only. */
Mesh MixedMesh() {
  Mesh m;
  const Vec3 axis = Vec3(1.0, 0.3, 0.1).normalized();
  for (int i = 0; i < 4; ++i) m.node_p_W.push_back(Vec3(0.2, -0.1, 0.5) + 0.6 * i * axis);
  m.node_p_W.push_back(m.node_p_W[1] + Vec3(0.1, 0.9, -0.2));  // 4
  m.node_p_W.push_back(Vec3(1.0, 0.4, 0.1));                   // 5
  m.node_role.assign(m.node_p_W.size(), NodeRole::kOther);
  m.beam_sections.push_back(Section(210e9, 7.67e-3, 3.04e-5, 5.12e-6, 7850.0, 0.5, 2e-4));
  m.beam_sections.push_back(Section(35e9, 0.06, 2.0e-4, 8.0e-4, 2500.0, 1.2, 5e-5));
  const Vec3 z_skew(0.1, -0.2, 1.0);
  m.beams.push_back({NodeIndex{0}, NodeIndex{1}, 0, z_skew, 0});
  m.beams.push_back({NodeIndex{1}, NodeIndex{2}, 0, z_skew, 0});
  m.beams.push_back({NodeIndex{2}, NodeIndex{3}, 1, Vec3(0.0, 1.0, 0.3), 1});
  m.beams.push_back({NodeIndex{1}, NodeIndex{4}, 1, Vec3(1.0, 0.0, 0.2), 1});
  Vec6 k, c;
  k << 2e8, 5e7, 6.5e7, 1e5, 2e5, 3e5;
  c << 1e4, 2e4, 7.5e4, 10.0, 20.0, 30.0;
  m.springs.push_back(Spring(2, 5, k, c, Vec3(0.0, 0.0, -0.1), Vec3(0.05, 0.1, 0.0), 0.4));
  m.springs.push_back(Spring(3, 5, 0.5 * k, 2.0 * c, Vec3(0.1, 0.0, 0.0), Vec3(-0.2, 0.1, 0.3), -0.9));
  m.springs.push_back(Spring(0, -1, 3.0 * k, c, Vec3::Zero(), Vec3::Zero(), 0.0));
  m.springs.push_back(Spring(5, -1, 1.5 * k, 0.5 * c, Vec3(0.0, 0.0, -0.3), Vec3(1.0, 2.0, 3.0), 1.1));
  m.springs.push_back(Spring(4, -1, k, c, Vec3(0.02, 0.0, 0.0), Vec3::Zero(), 0.2));
  return m;
}

/* The dense reference: element matrices scattered by their own DOF map 6·node + k. */
struct DenseSystem {
  MatX K, M, D_element, pattern;
};

DenseSystem DenseReference(const Mesh& m) {
  const int n = m.num_dofs();
  DenseSystem d{MatX::Zero(n, n), MatX::Zero(n, n), MatX::Zero(n, n), MatX::Zero(n, n)};
  auto scatter = [&](int n1, int n2, const Mat12& Ke, const Mat12& Me, const Mat12& De) {
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const int na = a == 0 ? n1 : n2, nb = b == 0 ? n1 : n2;
        if (na < 0 || nb < 0) continue;
        d.K.block<6, 6>(6 * na, 6 * nb) += Ke.block<6, 6>(6 * a, 6 * b);
        d.M.block<6, 6>(6 * na, 6 * nb) += Me.block<6, 6>(6 * a, 6 * b);
        d.D_element.block<6, 6>(6 * na, 6 * nb) += De.block<6, 6>(6 * a, 6 * b);
        d.pattern.block<6, 6>(6 * na, 6 * nb).setOnes();
      }
  };
  for (const BeamElement& b : m.beams) {
    const BeamSection& s = m.beam_sections[static_cast<size_t>(b.section)];
    Mat12 Ke, Me;
    CalcBeamMatrices(s, m.node_p_W[static_cast<size_t>(b.n1.value)], m.node_p_W[static_cast<size_t>(b.n2.value)],
                     b.z_ref_W, &Ke, &Me);
    scatter(b.n1.value, b.n2.value, Ke, Me, s.rayleigh_mass * Me + s.rayleigh_stiffness * Ke);
  }
  for (const SpringElement& s : m.springs) {
    Mat12 Ke, De;
    CalcSpringMatrices(s, &Ke, &De);
    scatter(s.n1.value, s.n2.value, Ke, Mat12::Zero(), De);
  }
  return d;
}

double MaxAbs(const MatX& A) { return A.cwiseAbs().maxCoeff(); }

TEST(Assembly, SparseKAndMEqualDenseSumOfElementMatrices) {
  const Mesh mesh = MixedMesh();
  const AssembledSystem sys = AssembleSystem(mesh, DampingOptions{});
  const DenseSystem ref = DenseReference(mesh);
  ASSERT_EQ(sys.K.rows(), mesh.num_dofs());
  EXPECT_LE(MaxAbs(MatX(sys.K) - ref.K), kSumTol * TolScale() * MaxAbs(ref.K));
  EXPECT_LE(MaxAbs(MatX(sys.M) - ref.M), kSumTol * TolScale() * MaxAbs(ref.M));
}

TEST(Assembly, GlobalMatricesAreSymmetric) {
  const AssembledSystem sys = AssembleSystem(MixedMesh(), DampingOptions{});
  for (const SparseMat* A : {&sys.K, &sys.M, &sys.D}) {
    const MatX dense(*A);
    EXPECT_LE(MaxAbs(dense - dense.transpose()), kSumTol * TolScale() * MaxAbs(dense));
  }
}

TEST(Assembly, PatternIsUnionOfElementBlocksAndSlotsPointAtTheirEntries) {
  const Mesh mesh = MixedMesh();
  const AssembledSystem sys = AssembleSystem(mesh, DampingOptions{});
  const DenseSystem ref = DenseReference(mesh);
  EXPECT_EQ(sys.K.nonZeros(), static_cast<Eigen::Index>(ref.pattern.sum()));
  EXPECT_EQ(sys.M.nonZeros(), sys.K.nonZeros());
  EXPECT_EQ(sys.D.nonZeros(), sys.K.nonZeros());
  const size_t n_elements = mesh.beams.size() + mesh.springs.size();
  ASSERT_EQ(sys.element_slots.size(), n_elements * 144);
  const int* outer = sys.K.outerIndexPtr();
  const int* inner = sys.K.innerIndexPtr();
  for (size_t e = 0; e < n_elements; ++e) {
    const bool is_beam = e < mesh.beams.size();
    const NodeIndex n1 = is_beam ? mesh.beams[e].n1 : mesh.springs[e - mesh.beams.size()].n1;
    const NodeIndex n2 = is_beam ? mesh.beams[e].n2 : mesh.springs[e - mesh.beams.size()].n2;
    const auto dofs = ElementDofs(n1, n2);
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(dofs[k], 6 * n1.value + k);
      EXPECT_EQ(dofs[6 + k], n2.is_ground() ? -1 : 6 * n2.value + k);
    }
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const int slot = sys.element_slots[e * 144 + static_cast<size_t>(12 * j + i)];
        if (dofs[i] < 0 || dofs[j] < 0) {
          EXPECT_EQ(slot, -1) << "element " << e << " entry " << i << "," << j;
          continue;
        }
        ASSERT_GE(slot, outer[dofs[j]]) << "element " << e;
        ASSERT_LT(slot, outer[dofs[j] + 1]) << "element " << e;
        EXPECT_EQ(inner[slot], dofs[i]) << "element " << e;
      }
  }
}

TEST(Assembly, PerElementRayleighDampingIsSectionCoefficientsPlusSpringDampers) {
  const Mesh mesh = MixedMesh();
  const AssembledSystem sys = AssembleSystem(mesh, DampingOptions{});
  const DenseSystem ref = DenseReference(mesh);
  EXPECT_LE(MaxAbs(MatX(sys.D) - ref.D_element), kSumTol * TolScale() * MaxAbs(ref.D_element));
  // Not a global Rayleigh matrix: the sections use different coefficients.
  EXPECT_GT(MaxAbs(MatX(sys.D) - (0.5 * ref.M + 2e-4 * ref.K)), 1e-3 * MaxAbs(ref.D_element));
}

TEST(Assembly, GlobalRayleighDampingIsAmMPlusAkK) {
  const Mesh mesh = MixedMesh();
  DampingOptions damping;
  damping.global = true;
  damping.global_mass_coefficient = 0.8;
  damping.global_stiffness_coefficient = 3e-4;
  const AssembledSystem sys = AssembleSystem(mesh, damping);
  const DenseSystem ref = DenseReference(mesh);
  const MatX expected = 0.8 * ref.M + 3e-4 * ref.K;  // spring dampers unused in this mode
  EXPECT_LE(MaxAbs(MatX(sys.D) - expected), kSumTol * TolScale() * MaxAbs(expected));
  EXPECT_LE(MaxAbs(MatX(sys.K) - ref.K), kSumTol * TolScale() * MaxAbs(ref.K));
}

TEST(AssemblyGravity, LoadSumsToTotalWeightAndItsMoment) {
  const Mesh mesh = MixedMesh();
  const Vec3 g(0.0, 0.0, -9.81);
  const VecX f = AssembleGravityLoad(mesh, g);
  ASSERT_EQ(f.size(), mesh.num_dofs());
  // Consistent loads are work-equivalent for rigid motions, which the beam interpolates exactly,
  // so the resultant force and its moment about the origin equal those of the distributed weight:
  // Σ ρAL g and Σ ρAL (x_mid × g).
  Vec3 weight = Vec3::Zero(), moment = Vec3::Zero();
  for (const BeamElement& b : mesh.beams) {
    const BeamSection& s = mesh.beam_sections[static_cast<size_t>(b.section)];
    const Vec3& p1 = mesh.node_p_W[static_cast<size_t>(b.n1.value)];
    const Vec3& p2 = mesh.node_p_W[static_cast<size_t>(b.n2.value)];
    const double m = s.density * s.A * (p2 - p1).norm();
    weight += m * g;
    moment += (0.5 * (p1 + p2)).cross(m * g);
  }
  Vec3 f_sum = Vec3::Zero(), m_sum = Vec3::Zero();
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 fi = f.segment<3>(6 * i);
    f_sum += fi;
    m_sum += f.segment<3>(6 * i + 3) + mesh.node_p_W[static_cast<size_t>(i)].cross(fi);
  }
  EXPECT_LT((f_sum - weight).norm(), kSumTol * TolScale() * weight.norm());
  EXPECT_LT((m_sum - moment).norm(), kSumTol * TolScale() * weight.norm() * 3.0);  // lever arms ≤ 3 m
  // Node 5 carries no beam: no load.
  EXPECT_EQ(f.segment<6>(30).norm(), 0.0);
}

TEST(AssemblyGravity, LoadIsSumOfConsistentElementLoads) {
  const Mesh mesh = MixedMesh();
  const Vec3 g(0.3, -0.2, -9.81);
  const VecX f = AssembleGravityLoad(mesh, g);
  VecX ref = VecX::Zero(mesh.num_dofs());
  for (const BeamElement& b : mesh.beams) {
    const BeamSection& s = mesh.beam_sections[static_cast<size_t>(b.section)];
    const Vec12 fe =
        CalcBeamUniformLoad(mesh.node_p_W[static_cast<size_t>(b.n1.value)],
                            mesh.node_p_W[static_cast<size_t>(b.n2.value)], b.z_ref_W, s.density * s.A * g);
    ref.segment<6>(6 * b.n1.value) += fe.head<6>();
    ref.segment<6>(6 * b.n2.value) += fe.tail<6>();
  }
  EXPECT_LE((f - ref).cwiseAbs().maxCoeff(), kSumTol * TolScale() * ref.cwiseAbs().maxCoeff());
}

TEST(AssemblyErrors, MissingNodeOrSectionIsReportedWithElementIndex) {
  auto expect_message = [](const Mesh& mesh, const std::string& text) {
    try {
      AssembleSystem(mesh, DampingOptions{});
      ADD_FAILURE() << "no error for: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  Mesh bad_node = MixedMesh();
  bad_node.beams[2].n2 = NodeIndex{17};
  expect_message(bad_node, "beam element 2 refers to node 17, but the mesh has 6 nodes");
  Mesh bad_section = MixedMesh();
  bad_section.beams[1].section = 5;
  expect_message(bad_section, "beam element 1 refers to section 5, which does not exist");
  Mesh bad_spring = MixedMesh();
  bad_spring.springs[3].n1 = kGround;
  expect_message(bad_spring, "spring element 3 refers to node -1");
}

}  // namespace
}  // namespace ferro::fem
