#include "fem/assembly.h"

#include <algorithm>

#include <fmt/format.h>

#include "common/error.h"
#include "fem/beam_element.h"
#include "fem/spring_element.h"

namespace ferro::fem {
namespace {

void CheckNode(const Mesh& mesh, NodeIndex n, bool ground_allowed, const char* what, size_t e) {
  if (n.is_ground() && ground_allowed) return;
  FERRO_THROW_UNLESS(
      n.value >= 0 && n.value < mesh.num_nodes(),
      fmt::format("{} element {} refers to node {}, but the mesh has {} nodes", what, e, n.value, mesh.num_nodes()));
}

/* Adds a 12×12 element block into the values of A through its slots. */
void Scatter(const Mat12& block, const int* slots, SparseMat* A) {
  double* values = A->valuePtr();
  for (int k = 0; k < 144; ++k) {
    if (slots[k] >= 0) values[slots[k]] += block.data()[k];
  }
}

/* The lumped (diagonal) 12×12 mass of one beam, see MassMatrixKind::kLumped. */
void CalcBeamLumpedMass(const BeamSection& s, const Vec3& p1_W, const Vec3& p2_W, Mat12* M) {
  const double L = (p2_W - p1_W).norm();
  FERRO_THROW_UNLESS(L > 0.0, "beam length must be > 0");
  const double m = 0.5 * s.density * s.A * L;
  const double J = 0.5 * s.density * (s.Iy + s.Iz) * L;
  M->setZero();
  for (int k = 0; k < 3; ++k) {
    (*M)(k, k) = (*M)(6 + k, 6 + k) = m;
    (*M)(3 + k, 3 + k) = (*M)(9 + k, 9 + k) = J;
  }
}

}  // namespace

LumpedNodalMasses CalcLumpedNodalMasses(const Mesh& mesh) {
  LumpedNodalMasses out;
  out.translational.assign(static_cast<size_t>(mesh.num_nodes()), 0.0);
  out.rotational.assign(static_cast<size_t>(mesh.num_nodes()), 0.0);
  Mat12 Me;
  for (size_t e = 0; e < mesh.beams.size(); ++e) {
    const BeamElement& b = mesh.beams[e];
    CheckNode(mesh, b.n1, false, "beam", e);
    CheckNode(mesh, b.n2, false, "beam", e);
    FERRO_THROW_UNLESS(b.section >= 0 && b.section < static_cast<int>(mesh.beam_sections.size()),
                       fmt::format("beam element {} refers to section {}, which does not exist", e, b.section));
    const auto n1 = static_cast<size_t>(b.n1.value);
    const auto n2 = static_cast<size_t>(b.n2.value);
    CalcBeamLumpedMass(mesh.beam_sections[static_cast<size_t>(b.section)], mesh.node_p_W[n1], mesh.node_p_W[n2], &Me);
    out.translational[n1] += Me(0, 0);
    out.translational[n2] += Me(6, 6);
    out.rotational[n1] += Me(3, 3);
    out.rotational[n2] += Me(9, 9);
  }
  return out;
}

std::array<int, 12> ElementDofs(NodeIndex n1, NodeIndex n2) {
  std::array<int, 12> dofs{};
  for (int k = 0; k < 6; ++k) {
    dofs[k] = n1.is_ground() ? -1 : kDofsPerNode * n1.value + k;
    dofs[6 + k] = n2.is_ground() ? -1 : kDofsPerNode * n2.value + k;
  }
  return dofs;
}

AssembledSystem AssembleSystem(const Mesh& mesh, const DampingOptions& damping, MassMatrixKind mass) {
  const int n_dof = mesh.num_dofs();
  const size_t n_beams = mesh.beams.size();
  const size_t n_elements = n_beams + mesh.springs.size();
  for (size_t e = 0; e < n_beams; ++e) {
    const BeamElement& b = mesh.beams[e];
    CheckNode(mesh, b.n1, false, "beam", e);
    CheckNode(mesh, b.n2, false, "beam", e);
    FERRO_THROW_UNLESS(b.section >= 0 && b.section < static_cast<int>(mesh.beam_sections.size()),
                       fmt::format("beam element {} refers to section {}, which does not exist", e, b.section));
  }
  for (size_t e = 0; e < mesh.springs.size(); ++e) {
    CheckNode(mesh, mesh.springs[e].n1, false, "spring", e);
    CheckNode(mesh, mesh.springs[e].n2, true, "spring", e);
  }

  // 1. The pattern: union of all element blocks (structural zeros included, so that the
  //    three matrices share it and refills never change it).
  std::vector<std::array<int, 12>> dofs(n_elements);
  for (size_t e = 0; e < n_beams; ++e) dofs[e] = ElementDofs(mesh.beams[e].n1, mesh.beams[e].n2);
  for (size_t e = 0; e < mesh.springs.size(); ++e)
    dofs[n_beams + e] = ElementDofs(mesh.springs[e].n1, mesh.springs[e].n2);

  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(n_elements * 144);
  for (const auto& d : dofs)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i)
        if (d[i] >= 0 && d[j] >= 0) triplets.emplace_back(d[i], d[j], 0.0);
  AssembledSystem sys;
  sys.K.resize(n_dof, n_dof);
  sys.K.setFromTriplets(triplets.begin(), triplets.end());
  sys.K.makeCompressed();
  triplets.clear();
  triplets.shrink_to_fit();

  // 2. Element → slot maps, found once by binary search in each column.
  sys.element_slots.assign(n_elements * 144, -1);
  const int* outer = sys.K.outerIndexPtr();
  const int* inner = sys.K.innerIndexPtr();
  for (size_t e = 0; e < n_elements; ++e) {
    const auto& d = dofs[e];
    for (int j = 0; j < 12; ++j) {
      if (d[j] < 0) continue;
      for (int i = 0; i < 12; ++i) {
        if (d[i] < 0) continue;
        const int* begin = inner + outer[d[j]];
        const int* end = inner + outer[d[j] + 1];
        const int* it = std::lower_bound(begin, end, d[i]);
        FERRO_DEMAND(it != end && *it == d[i]);
        sys.element_slots[e * 144 + static_cast<size_t>(j * 12 + i)] = static_cast<int>(it - inner);
      }
    }
  }

  // 3. Values.
  sys.M = sys.K;
  sys.D = sys.K;
  Mat12 Ke, Me, De;
  for (size_t e = 0; e < n_beams; ++e) {
    const BeamElement& b = mesh.beams[e];
    const BeamSection& s = mesh.beam_sections[static_cast<size_t>(b.section)];
    const Vec3& p1 = mesh.node_p_W[static_cast<size_t>(b.n1.value)];
    const Vec3& p2 = mesh.node_p_W[static_cast<size_t>(b.n2.value)];
    if (mass == MassMatrixKind::kLumped) {
      CalcBeamMatrices(s, p1, p2, b.z_ref_W, &Ke, nullptr);
      CalcBeamLumpedMass(s, p1, p2, &Me);
    } else {
      CalcBeamMatrices(s, p1, p2, b.z_ref_W, &Ke, &Me);
    }
    const int* slots = &sys.element_slots[e * 144];
    Scatter(Ke, slots, &sys.K);
    Scatter(Me, slots, &sys.M);
    if (!damping.global) {
      De = s.rayleigh_mass * Me + s.rayleigh_stiffness * Ke;
      Scatter(De, slots, &sys.D);
    }
  }
  for (size_t e = 0; e < mesh.springs.size(); ++e) {
    CalcSpringMatrices(mesh.springs[e], &Ke, &De);
    const int* slots = &sys.element_slots[(n_beams + e) * 144];
    Scatter(Ke, slots, &sys.K);
    if (!damping.global) Scatter(De, slots, &sys.D);
  }
  if (damping.global) {
    const int nnz = static_cast<int>(sys.K.nonZeros());
    for (int k = 0; k < nnz; ++k)
      sys.D.valuePtr()[k] = damping.global_mass_coefficient * sys.M.valuePtr()[k] +
                            damping.global_stiffness_coefficient * sys.K.valuePtr()[k];
  }
  return sys;
}

VecX AssembleGravityLoad(const Mesh& mesh, const Vec3& g_W) {
  VecX f = VecX::Zero(mesh.num_dofs());
  for (size_t e = 0; e < mesh.beams.size(); ++e) {
    const BeamElement& b = mesh.beams[e];
    CheckNode(mesh, b.n1, false, "beam", e);
    CheckNode(mesh, b.n2, false, "beam", e);
    FERRO_THROW_UNLESS(b.section >= 0 && b.section < static_cast<int>(mesh.beam_sections.size()),
                       fmt::format("beam element {} refers to section {}, which does not exist", e, b.section));
    const BeamSection& s = mesh.beam_sections[static_cast<size_t>(b.section)];
    const Vec12 fe =
        CalcBeamUniformLoad(mesh.node_p_W[static_cast<size_t>(b.n1.value)],
                            mesh.node_p_W[static_cast<size_t>(b.n2.value)], b.z_ref_W, s.density * s.A * g_W);
    const auto d = ElementDofs(b.n1, b.n2);
    for (int k = 0; k < 12; ++k) f[d[k]] += fe[k];
  }
  return f;
}

}  // namespace ferro::fem
