#include "calculix/calculix_dynamic_deck.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"
#include "fem/assembly.h"
#include "fem/beam_element.h"
#include "calculix/calculix_deck.h"

namespace ferro::calculix {
namespace {

namespace fs = std::filesystem;

/* A real for ccx: at most 20 characters (ccx reads (f20.0)) and always with a '.' (a *SPRING
   line without one is read as DOF numbers). */
std::string Real(double x) {
  std::string s = fmt::format("{}", x);
  if (s.size() > 20) s = fmt::format("{:.13e}", x);
  if (s.find('.') == std::string::npos) {
    const size_t e = s.find_first_of("eE");
    s = e == std::string::npos ? s + "." : s.substr(0, e) + "." + s.substr(e);
  }
  return s;
}

/* Adds c·(x_b − x_a) of the 3 DOFs starting at local offset `first` (0: u, 3: θ) of nodes a, b
   to the terms (b < 0: ground, a < 0: ground). */
void AddDifference(int a, int b, int first, const Vec3& c, double scale, CalculixMode* m) {
  for (int i = 0; i < 3; ++i) {
    if (c[i] == 0.0) continue;
    if (b >= 0) m->terms.emplace_back(fem::kDofsPerNode * b + first + i, scale * c[i]);
    if (a >= 0) m->terms.emplace_back(fem::kDofsPerNode * a + first + i, -scale * c[i]);
  }
}

/* Merges repeated DOFs and drops zero terms. */
void Compact(CalculixMode* m) {
  std::map<int, double> sum;
  for (const auto& [d, c] : m->terms) sum[d] += c;
  m->terms.clear();
  for (const auto& [d, c] : sum)
    if (c != 0.0) m->terms.emplace_back(d, c);
}

}  // namespace

std::vector<CalculixMode> CalcCalculixModes(const fem::Mesh& mesh) {
  std::vector<CalculixMode> modes;
  for (const fem::BeamElement& b : mesh.beams) {
    const fem::BeamSection& s = mesh.beam_sections.at(static_cast<size_t>(b.section));
    const int na = b.n1.value, nb = b.n2.value;
    const Vec3& pa = mesh.node_p_W.at(static_cast<size_t>(na));
    const Vec3& pb = mesh.node_p_W.at(static_cast<size_t>(nb));
    const Mat3 R = fem::CalcBeamFrame(pa, pb, b.z_ref_W);
    const Vec3 ex = R.col(0), ey = R.col(1), ez = R.col(2);
    const double L = (pb - pa).norm();
    CalculixMode m;
    // Axial and torsion.
    m = {};
    AddDifference(na, nb, 0, ex, 1.0, &m);
    m.k = s.E * s.A / L;
    modes.push_back(m);
    m = {};
    AddDifference(na, nb, 3, ex, 1.0, &m);
    m.k = s.G * s.J / L;
    modes.push_back(m);
    // Bending: (θ_a + θ_b)·r ∓ 2 t·(u_b − u_a)/L and (θ_a − θ_b)·r.
    const auto bending = [&](const Vec3& r, const Vec3& t, double sign, double I) {
      CalculixMode sym;
      AddDifference(-1, na, 3, r, 1.0, &sym);
      AddDifference(-1, nb, 3, r, 1.0, &sym);
      AddDifference(na, nb, 0, t, sign * 2.0 / L, &sym);
      sym.k = 3.0 * s.E * I / L;
      modes.push_back(sym);
      CalculixMode anti;
      AddDifference(nb, na, 3, r, 1.0, &anti);
      anti.k = s.E * I / L;
      modes.push_back(anti);
    };
    bending(ez, ey, -1.0, s.Iz);  // Lx–Ly plane: v along Ly, θz = dv/dx
    bending(ey, ez, +1.0, s.Iy);  // Lx–Lz plane: w along Lz, θy = −dw/dx
  }
  for (const fem::SpringElement& e : mesh.springs) {
    const int n1 = e.n1.value, n2 = e.n2.is_ground() ? -1 : e.n2.value;
    for (int i = 0; i < 6; ++i) {
      if (e.stiffness[i] == 0.0) continue;
      const Vec3 c = e.R_WS.col(i % 3);
      CalculixMode m;
      if (i < 3) {
        AddDifference(n1, n2, 0, c, 1.0, &m);
        // u_P = u + θ × r: c·(θ × r) = θ·(r × c).
        AddDifference(-1, n1, 3, -e.offset1_W.cross(c), 1.0, &m);
        if (n2 >= 0) AddDifference(-1, n2, 3, e.offset2_W.cross(c), 1.0, &m);
      } else {
        AddDifference(n1, n2, 3, c, 1.0, &m);
      }
      m.k = e.stiffness[i];
      modes.push_back(m);
    }
  }
  for (CalculixMode& m : modes) Compact(&m);
  return modes;
}

void WriteCalculixDynamicDeck(const fem::Mesh& mesh, const CalculixDynamicCase& c, const std::string& path) {
  const int N = mesh.num_nodes();
  const int n_dof = mesh.num_dofs();
  FERRO_THROW_UNLESS(c.dt > 0.0 && c.num_steps >= 1, "ccx dynamic deck: expected dt > 0 and num_steps >= 1");
  FERRO_THROW_UNLESS(
      c.loads.size() == static_cast<size_t>(c.num_steps) + 1,
      fmt::format("ccx dynamic deck: expected {} load vectors, got {}", c.num_steps + 1, c.loads.size()));
  for (const VecX& f : c.loads)
    FERRO_THROW_UNLESS(f.size() == n_dof, "ccx dynamic deck: a load vector has the wrong size");
  const auto T = [](int n) { return n + 1; };
  const auto Rn = [N](int n) { return N + n + 1; };
  const auto ccx_node = [&](int dof) { return dof % 6 < 3 ? T(dof / 6) : Rn(dof / 6); };
  const auto ccx_dof = [](int dof) { return dof % 6 % 3 + 1; };

  std::vector<CalculixMode> modes = CalcCalculixModes(mesh);
  // ccx's matrix structure (mastruct) only holds the DOF pairs that some element couples, but the
  // MASS elements add their full 3×3 block: two directions of one node that no spring couples
  // (e.g. ux and uy of a rail node) then stop ccx ("*ERROR in add_sm_ei: coefficient should be
  // 0", exit 201). A zero-stiffness mode x1 + x2 + x3 per T and R node puts every pair in the
  // structure and adds nothing.
  for (int n = 0; n < N; ++n)
    for (int first : {0, 3}) {
      CalculixMode z;
      for (int i = 0; i < 3; ++i) z.terms.emplace_back(fem::kDofsPerNode * n + first + i, 1.0);
      modes.push_back(z);
    }
  const fem::LumpedNodalMasses mass = fem::CalcLumpedNodalMasses(mesh);
  const int n_q = static_cast<int>(modes.size());
  const int q0 = 2 * N + 1;

  std::ostringstream o;
  o << "** Ferro: CalculiX direct integration (calculix/calculix_dynamic_deck.h): T nodes 1.." << N << " (u), R nodes "
    << N + 1 << ".." << 2 * N << " (theta as translations), mode nodes " << q0 << ".." << q0 + n_q - 1 << "\n*NODE\n";
  for (int n = 0; n < N; ++n) {
    const Vec3& p = mesh.node_p_W[static_cast<size_t>(n)];
    o << T(n) << ',' << Real(p.x()) << ',' << Real(p.y()) << ',' << Real(p.z()) << '\n';
  }
  for (int n = 0; n < N; ++n) {
    const Vec3& p = mesh.node_p_W[static_cast<size_t>(n)];
    o << Rn(n) << ',' << Real(p.x()) << ',' << Real(p.y()) << ',' << Real(p.z()) << '\n';
  }
  for (int q = 0; q < n_q; ++q) o << q0 + q << ",0.,0.,0.\n";

  // Masses, one elset per distinct value.
  int element = 1;
  std::map<double, std::vector<int>> mass_sets;  // value → ccx nodes
  for (int n = 0; n < N; ++n) {
    if (mass.translational[static_cast<size_t>(n)] > 0.0)
      mass_sets[mass.translational[static_cast<size_t>(n)]].push_back(T(n));
    if (mass.rotational[static_cast<size_t>(n)] > 0.0)
      mass_sets[mass.rotational[static_cast<size_t>(n)]].push_back(Rn(n));
  }
  int set_index = 0;
  std::ostringstream mass_cards;
  for (const auto& [value, nodes] : mass_sets) {
    o << "*ELEMENT,TYPE=MASS,ELSET=EM" << set_index << '\n';
    for (int node : nodes) o << element++ << ',' << node << '\n';
    mass_cards << "*MASS,ELSET=EM" << set_index << '\n' << Real(value) << '\n';
    ++set_index;
  }
  // Mode springs, one elset per k; mode m sits on DOF 1 of node q0 + m.
  std::map<std::pair<int, double>, std::vector<size_t>> spring_sets;  // (dof, k) → modes
  for (size_t m = 0; m < modes.size(); ++m) spring_sets[{1, modes[m].k}].push_back(m);
  set_index = 0;
  for (const auto& [key, members] : spring_sets) {
    o << "*ELEMENT,TYPE=SPRING1,ELSET=ES" << set_index << '\n';
    for (size_t m : members) o << element++ << ',' << q0 + static_cast<int>(m) << '\n';
    ++set_index;
  }
  o << mass_cards.str();
  set_index = 0;
  for (const auto& [key, elements] : spring_sets) {
    o << "*SPRING,ELSET=ES" << set_index << '\n' << key.first << '\n' << Real(key.second) << '\n';
    ++set_index;
  }
  // Mode equations: u_Q,j − Σ c·x = 0 (u_Q,j first: the dependent DOF).
  o << "*EQUATION\n";
  for (size_t m = 0; m < modes.size(); ++m) {
    const int q = q0 + static_cast<int>(m);
    const int j = 1;
    o << modes[m].terms.size() + 1 << '\n' << q << ',' << j << ",1.";
    int on_line = 1;
    for (const auto& [dof, coef] : modes[m].terms) {
      o << (on_line == 4 ? "\n" : ",") << ccx_node(dof) << ',' << ccx_dof(dof) << ',' << Real(-coef);
      on_line = on_line == 4 ? 1 : on_line + 1;
    }
    o << '\n';
  }
  o << "*BOUNDARY\n";
  for (int q = 0; q < n_q; ++q) o << q0 + q << ",2,3\n";

  // Amplitudes, one per loaded DOF.
  std::vector<int> loaded;
  for (int d = 0; d < n_dof; ++d)
    for (const VecX& f : c.loads)
      if (f[d] != 0.0) {
        loaded.push_back(d);
        break;
      }
  for (int d : loaded) {
    o << "*AMPLITUDE,NAME=A" << d << '\n';
    for (int k = 0; k <= c.num_steps; ++k)
      o << Real(k * c.dt) << ',' << Real(c.loads[static_cast<size_t>(k)][d])
        << ((k % 4 == 3 || k == c.num_steps) ? "\n" : ",");
  }
  o << "*NSET,NSET=NPRINT\n";
  for (int n : c.print_nodes) {
    FERRO_THROW_UNLESS(n >= 0 && n < N, fmt::format("ccx dynamic deck: print node {} does not exist", n));
    o << T(n) << ',' << Rn(n) << '\n';
  }
  o << "*STEP,INC=" << c.num_steps + 100 << "\n*DYNAMIC,DIRECT,ALPHA=0.\n"
    << Real(c.dt) << ',' << Real(c.num_steps * c.dt) << '\n';
  for (int d : loaded) o << "*CLOAD,AMPLITUDE=A" << d << '\n' << ccx_node(d) << ',' << ccx_dof(d) << ",1.\n";
  o << "*NODE PRINT,NSET=NPRINT\nU\n*END STEP\n";

  std::ofstream file(path);
  FERRO_THROW_UNLESS(file.good(), fmt::format("cannot write '{}'", path));
  file << o.str();
  FERRO_THROW_UNLESS(file.good(), fmt::format("cannot write '{}'", path));
}

bool RunCalculixDynamic(const std::string& deck_path, const CalculixDynamicCase& c, CalculixDynamicResult* result,
                        std::string* message, const std::string& ccx) {
  const fs::path p(deck_path);
  const std::string job = p.stem().string();
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const auto t0 = std::chrono::steady_clock::now();
  const cosim::ChildExit exit = RunCcxJob(ccx, dir, job, 1);
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto tail = [&]() {
    std::ifstream in((dir / (job + ".log")).string());
    std::ostringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    return text.size() > 2000 ? text.substr(text.size() - 2000) : text;
  };
  if (!exit.ok()) {
    *message = fmt::format("ccx {}:\n{}", exit.Describe(), tail());
    return false;
  }
  // Row of each printed ccx node in the result vector.
  std::map<int, int> slot;  // ccx node → 6·i (+3 for R)
  std::ifstream in((dir / (job + ".dat")).string());
  if (!in.good()) {
    *message = "no .dat file written by ccx:\n" + tail();
    return false;
  }
  // The T/R numbering needs the mesh size: recover it from the deck's header comment.
  int mesh_nodes = -1;
  {
    std::ifstream deck(deck_path);
    std::string first;
    std::getline(deck, first);
    const size_t a = first.find("T nodes 1..");
    if (a != std::string::npos) mesh_nodes = std::stoi(first.substr(a + 11));
  }
  if (mesh_nodes < 0) {
    *message = "not a deck of WriteCalculixDynamicDeck: " + deck_path;
    return false;
  }
  for (size_t i = 0; i < c.print_nodes.size(); ++i) {
    slot[c.print_nodes[i] + 1] = static_cast<int>(6 * i);
    slot[mesh_nodes + c.print_nodes[i] + 1] = static_cast<int>(6 * i + 3);
  }
  result->u.assign(static_cast<size_t>(c.num_steps), VecX::Constant(static_cast<int>(6 * c.print_nodes.size()), NAN));
  std::string line;
  int k = -1;
  while (std::getline(in, line)) {
    const size_t at = line.find("displacements (vx,vy,vz)");
    if (at != std::string::npos) {
      const size_t tpos = line.find("time");
      const double t = std::stod(line.substr(tpos + 4));
      const double kk = t / c.dt;
      k = static_cast<int>(std::lround(kk));
      if (std::abs(kk - k) > 1e-3 || k < 1 || k > c.num_steps) k = -1;
      continue;
    }
    if (k < 0) continue;
    std::istringstream s(line);
    int node = 0;
    double v[3];
    if (!(s >> node >> v[0] >> v[1] >> v[2])) continue;
    const auto it = slot.find(node);
    if (it == slot.end()) continue;
    for (int i = 0; i < 3; ++i) result->u[static_cast<size_t>(k - 1)][it->second + i] = v[i];
  }
  for (int j = 0; j < c.num_steps; ++j)
    if (!result->u[static_cast<size_t>(j)].allFinite()) {
      *message = fmt::format("increment {} (t = {}) missing in the .dat\n{}", j + 1, (j + 1) * c.dt, tail());
      return false;
    }
  return true;
}

}  // namespace ferro::calculix
