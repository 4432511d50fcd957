#include "calculix/calculix_deck.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::calculix {
namespace {

namespace fs = std::filesystem;

/* ccx reads every real with Fortran '(f20.0)' from the first 20 characters of a field, and a
   *SPRING line without a decimal point is taken for a line of DOF numbers: every real we write
   has at most 20 characters and a '.'. The shortest round-trip form is used when it fits. */
std::string Num(double x) {
  FERRO_THROW_UNLESS(std::isfinite(x), "CalculiX deck: a non-finite number cannot be written");
  std::string s = fmt::format("{}", x);
  for (int digits = 16; digits >= 6; --digits) {
    if (s.find('.') == std::string::npos) {
      const size_t e = s.find_first_of("eE");
      s = e == std::string::npos ? s + "." : s.substr(0, e) + "." + s.substr(e);
    }
    if (s.size() <= 20) return s;
    s = fmt::format("{:.{}e}", x, digits);
  }
  FERRO_DEMAND(false);
  return s;
}

/* Reference displacement for the refinement pass: 14 significant digits in 20 characters,
   parsed back with strtod so that reader and ccx use the same double. */
std::string RefNum(double x) {
  if (!(std::abs(x) >= 1e-99)) return "0.";
  return fmt::format("{:.13e}", x);
}

/* The local frame of a beam (columns Lx, Ly, Lz), computed here from the definition in
   fem/mesh.h rather than by fem::CalcBeamFrame, so that the cross-check is independent. */
Mat3 BeamFrame(const Vec3& p1, const Vec3& p2, const Vec3& z_ref, size_t e) {
  const Vec3 d = p2 - p1;
  const double L = d.norm();
  FERRO_THROW_UNLESS(L > 0.0, fmt::format("CalculiX deck: beam {} has coincident nodes", e));
  const Vec3 ex = d / L;
  Vec3 ez = z_ref - z_ref.dot(ex) * ex;
  FERRO_THROW_UNLESS(ez.norm() > 1e-8 * z_ref.norm() && ez.norm() > 0.0,
                     fmt::format("CalculiX deck: beam {}: z_ref is parallel to the beam axis", e));
  ez.normalize();
  Mat3 R;
  R.col(0) = ex;
  R.col(1) = ez.cross(ex);
  R.col(2) = ez;
  return R;
}

/* Elements of one kind sharing one property card (section, spring constant). */
struct ElementSet {
  std::string type;                            // U1, SPRING1, SPRING2
  std::string property;                        // the card(s) after the element definitions
  std::vector<std::array<int, 3>> elements{};  // id, node a, node b (b = 0 for SPRING1)
};

class DeckBuilder {
 public:
  explicit DeckBuilder(const fem::Mesh& mesh) : mesh_(mesh), n_(mesh.num_nodes()), rotation_node_(n_, 0) {
    next_node_ = n_ + 1;
  }

  void AddBeam(size_t e);
  void AddSpring(size_t e);
  std::string Finish(const VecX& f) const;

 private:
  int NewNode(const Vec3& p) {
    aux_nodes_ << next_node_ << ',' << Num(p.x()) << ',' << Num(p.y()) << ',' << Num(p.z()) << '\n';
    return next_node_++;
  }
  /* ccx node carrying θ of mesh node n (0-based) as its translations. */
  int RotationNode(int n) {
    int& q = rotation_node_[static_cast<size_t>(n)];
    if (q == 0) {
      q = NewNode(mesh_.node_p_W[static_cast<size_t>(n)]);
      for (int i = 1; i <= 3; ++i) equations_ << "2\n" << q << ',' << i << ",1.," << n + 1 << ',' << i + 3 << ",-1.\n";
    }
    return q;
  }
  /* ccx node whose translations are those of the point n + r (rigid offset, small rotations):
     u_P = u + θ × r. */
  int OffsetNode(int n, const Vec3& r) {
    if (r.squaredNorm() == 0.0) return n + 1;
    const int p = NewNode(mesh_.node_p_W[static_cast<size_t>(n)] + r);
    const int node = n + 1;
    // u_P,x − u_x − r_z θ_y + r_y θ_z = 0; u_P,y − u_y − r_x θ_z + r_z θ_x = 0;
    // u_P,z − u_z − r_y θ_x + r_x θ_y = 0 (terms with a zero coefficient are left out).
    const int rot_dof[3][2] = {{5, 6}, {6, 4}, {4, 5}};
    const double coef[3][2] = {{-r.z(), r.y()}, {-r.x(), r.z()}, {-r.y(), r.x()}};
    for (int i = 0; i < 3; ++i) {
      std::string terms = fmt::format("{},{},1.,{},{},-1.", p, i + 1, node, i + 1);
      int count = 2;
      for (int k = 0; k < 2; ++k) {
        if (coef[i][k] == 0.0) continue;
        terms += fmt::format(",{},{},{}", node, rot_dof[i][k], Num(coef[i][k]));
        ++count;
      }
      equations_ << count << '\n' << terms << '\n';
    }
    return p;
  }
  /* Orientation name for a frame given by its first two axes; "" for the world frame. */
  std::string Orientation(const Vec3& a, const Vec3& b) {
    if (a == Vec3::UnitX() && b == Vec3::UnitY()) return "";
    const std::string key =
        fmt::format("{},{},{},{},{},{}", Num(a.x()), Num(a.y()), Num(a.z()), Num(b.x()), Num(b.y()), Num(b.z()));
    auto it = orientations_.find(key);
    if (it == orientations_.end()) {
      it = orientations_.emplace(key, fmt::format("OR{}", orientations_.size() + 1)).first;
    }
    return it->second;
  }
  /* Adds an element to the set of its (type, property) key. */
  void AddElement(const std::string& type, const std::string& property, int a, int b) {
    const std::string key = type + '|' + property;
    auto it = set_index_.find(key);
    if (it == set_index_.end()) {
      it = set_index_.emplace(key, sets_.size()).first;
      sets_.push_back(ElementSet{type, property, {}});
    }
    sets_[it->second].elements.push_back({next_element_++, a, b});
  }
  /* A linear spring on DOF `dof` (1–3) of node a (to ground) or between nodes a and b. */
  void AddLinearSpring(int a, int b, int dof, double k, const std::string& orientation) {
    if (k == 0.0) return;
    const std::string o = orientation.empty() ? "" : ",ORIENTATION=" + orientation;
    if (b == 0)
      AddElement("SPRING1", fmt::format("{}\n{}\n{}\n", o, dof, Num(k)), a, 0);
    else
      AddElement("SPRING2", fmt::format("{}\n{},{}\n{}\n", o, dof, dof, Num(k)), a, b);
  }
  std::string Material(double E, double nu) {
    const std::string key = Num(E) + ',' + Num(nu);
    auto it = materials_.find(key);
    if (it == materials_.end()) it = materials_.emplace(key, fmt::format("M{}", materials_.size() + 1)).first;
    return it->second;
  }

  const fem::Mesh& mesh_;
  int n_;
  int next_node_{1};
  int next_element_{1};
  std::vector<int> rotation_node_;
  std::ostringstream aux_nodes_;
  std::ostringstream equations_;
  std::map<std::string, std::string> orientations_;  // key → name
  std::map<std::string, std::string> materials_;     // "E,nu" → name
  std::map<std::string, size_t> set_index_;
  std::vector<ElementSet> sets_;
  int beams_with_torsion_spring_{0};
};

void DeckBuilder::AddBeam(size_t e) {
  const fem::BeamElement& b = mesh_.beams[e];
  FERRO_THROW_UNLESS(b.n1.value >= 0 && b.n1.value < n_ && b.n2.value >= 0 && b.n2.value < n_,
                     fmt::format("CalculiX deck: beam {} refers to a node outside 0..{}", e, n_ - 1));
  FERRO_THROW_UNLESS(b.section >= 0 && b.section < static_cast<int>(mesh_.beam_sections.size()),
                     fmt::format("CalculiX deck: beam {} refers to section {}, which does not exist", e, b.section));
  const fem::BeamSection& s = mesh_.beam_sections[static_cast<size_t>(b.section)];
  FERRO_THROW_UNLESS(s.E > 0.0 && s.G > 0.0 && s.A > 0.0 && s.Iy > 0.0 && s.Iz > 0.0 && s.J > 0.0,
                     fmt::format("CalculiX deck: section '{}' needs E, G, A, Iy, Iz, J > 0", s.name));
  const Vec3& p1 = mesh_.node_p_W[static_cast<size_t>(b.n1.value)];
  const Vec3& p2 = mesh_.node_p_W[static_cast<size_t>(b.n2.value)];
  const Mat3 R = BeamFrame(p1, p2, b.z_ref_W, e);
  const double L = (p2 - p1).norm();

  // Torsion: U1's is G'(I11 + I22)/L with G' = E/(2(1 + ν')), and ccx accepts only ν' < 0.5.
  const double nu_needed = s.E * (s.Iy + s.Iz) / (2.0 * s.G * s.J) - 1.0;
  const double nu = std::clamp(nu_needed, 0.0, 0.45);
  const double G_u1 = s.E / (2.0 * (1.0 + nu));
  const double k_torsion_missing = (s.G * s.J - G_u1 * (s.Iy + s.Iz)) / L;
  const std::string material = Material(s.E, nu);

  // Two U1 parts, each bending only in its own (correct) I11 plane.
  const double I11[2] = {s.Iz, s.Iy};
  const Vec3 dir1[2] = {R.col(1), R.col(2)};
  const double a = 0.5 * s.A;
  for (int part = 0; part < 2; ++part) {
    const double kappa = std::max(1.0, 1e15 * 12.0 * s.E * I11[part] / (G_u1 * a * L * L));
    const Vec3& d = dir1[part];
    const std::string property = fmt::format(",MATERIAL={},SECTION=GENERAL\n{},{},0.,0.,{}\n{},{},{}\n", material,
                                             Num(a), Num(I11[part]), Num(kappa), Num(d.x()), Num(d.y()), Num(d.z()));
    AddElement("U1", property, b.n1.value + 1, b.n2.value + 1);
  }
  if (nu != nu_needed && std::abs(k_torsion_missing) > 1e-14 * s.G * s.J / L) {
    const std::string o = Orientation(R.col(0), R.col(1));
    AddLinearSpring(RotationNode(b.n1.value), RotationNode(b.n2.value), 1, k_torsion_missing, o);
    ++beams_with_torsion_spring_;
  }
}

void DeckBuilder::AddSpring(size_t e) {
  const fem::SpringElement& sp = mesh_.springs[e];
  FERRO_THROW_UNLESS(sp.n1.value >= 0 && sp.n1.value < n_ && (sp.n2.is_ground() || sp.n2.value < n_),
                     fmt::format("CalculiX deck: spring {} refers to a node outside 0..{}", e, n_ - 1));
  FERRO_THROW_UNLESS((sp.R_WS.transpose() * sp.R_WS - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-9,
                     fmt::format("CalculiX deck: spring {}: R_WS is not orthonormal", e));
  // The stiffness is diagonal in S, so the sign of each axis does not matter: ccx builds its
  // third axis as a × b, which is ±the third column of R_WS.
  const std::string o = Orientation(sp.R_WS.col(0), sp.R_WS.col(1));
  const bool ground = sp.n2.is_ground();
  const bool translational = sp.stiffness.head<3>().cwiseAbs().maxCoeff() > 0.0;
  const bool rotational = sp.stiffness.tail<3>().cwiseAbs().maxCoeff() > 0.0;
  if (translational) {
    // A fixed ground point does not move, whatever its offset.
    const int a = OffsetNode(sp.n1.value, sp.offset1_W);
    const int b = ground ? 0 : OffsetNode(sp.n2.value, sp.offset2_W);
    for (int i = 0; i < 3; ++i) AddLinearSpring(a, b, i + 1, sp.stiffness[i], o);
  }
  if (rotational) {
    const int a = RotationNode(sp.n1.value);
    const int b = ground ? 0 : RotationNode(sp.n2.value);
    for (int i = 0; i < 3; ++i) AddLinearSpring(a, b, i + 1, sp.stiffness[3 + i], o);
  }
}

std::string DeckBuilder::Finish(const VecX& f) const {
  std::ostringstream out;
  out << "** Ferro static deck for CalculiX 2.20, written by ferro::calculix::WriteCalculixDeck.\n"
      << "** Modelling choices and ccx traps: docs/calculix.md. Do not edit the 'ferro:' lines.\n"
      << "** ferro: nodes " << n_ << '\n'
      << "** ferro: next_node " << next_node_ << '\n'
      << "** ferro: next_element " << next_element_ << '\n'
      << "** " << mesh_.beams.size() << " beams as " << 2 * mesh_.beams.size() << " U1 elements ("
      << beams_with_torsion_spring_ << " with a torsion spring), " << mesh_.springs.size() << " springs\n";
  out << "*NODE\n";
  for (int n = 0; n < n_; ++n) {
    const Vec3& p = mesh_.node_p_W[static_cast<size_t>(n)];
    out << n + 1 << ',' << Num(p.x()) << ',' << Num(p.y()) << ',' << Num(p.z()) << '\n';
  }
  out << aux_nodes_.str();
  out << "*USER ELEMENT,TYPE=U1,INTEGRATION POINTS=2,MAXDOF=6,NODES=2\n";
  for (size_t i = 0; i < sets_.size(); ++i) {
    const ElementSet& set = sets_[i];
    out << "*ELEMENT,TYPE=" << set.type << ",ELSET=E" << i + 1 << '\n';
    for (const auto& el : set.elements) {
      out << el[0] << ',' << el[1];
      if (el[2] != 0) out << ',' << el[2];
      out << '\n';
    }
  }
  out << "*NSET,NSET=NFERRO,GENERATE\n1," << n_ << ",1\n";
  for (const auto& [key, name] : materials_) {
    const size_t c = key.find(',');
    out << "*MATERIAL,NAME=" << name << "\n*ELASTIC\n" << key.substr(0, c) << ',' << key.substr(c + 1) << '\n';
  }
  for (const auto& [key, name] : orientations_) {
    out << "*ORIENTATION,NAME=" << name << ",SYSTEM=RECTANGULAR\n" << key << '\n';
  }
  for (size_t i = 0; i < sets_.size(); ++i) {
    const ElementSet& set = sets_[i];
    if (set.type == "U1")
      out << "*BEAM SECTION,ELSET=E" << i + 1 << set.property;
    else
      out << "*SPRING,ELSET=E" << i + 1 << set.property;
  }
  const std::string eq = equations_.str();
  if (!eq.empty()) out << "*EQUATION\n" << eq;
  out << "** ferro: end of model data\n";
  out << "*STEP\n*STATIC\n";
  bool any = false;
  for (int k = 0; k < f.size(); ++k) {
    if (f[k] == 0.0) continue;
    if (!any) out << "*CLOAD\n";
    any = true;
    out << k / fem::kDofsPerNode + 1 << ',' << k % fem::kDofsPerNode + 1 << ',' << Num(f[k]) << '\n';
  }
  out << "*NODE PRINT,NSET=NFERRO\nU\n";
  out << "** ferro: end of step\n*END STEP\n";
  return out.str();
}

/* Closed-form consistent nodal loads of the uniform line load q = ρ·A·g on every beam. */
void AddGravity(const fem::Mesh& mesh, const Vec3& g_W, VecX* f) {
  for (size_t e = 0; e < mesh.beams.size(); ++e) {
    const fem::BeamElement& b = mesh.beams[e];
    const fem::BeamSection& s = mesh.beam_sections[static_cast<size_t>(b.section)];
    const Vec3& p1 = mesh.node_p_W[static_cast<size_t>(b.n1.value)];
    const Vec3& p2 = mesh.node_p_W[static_cast<size_t>(b.n2.value)];
    const double L = (p2 - p1).norm();
    const Vec3 ex = (p2 - p1) / L;
    const Vec3 q = s.density * s.A * g_W;
    const Vec3 m1 = L * L / 12.0 * ex.cross(q);
    const int d1 = fem::kDofsPerNode * b.n1.value;
    const int d2 = fem::kDofsPerNode * b.n2.value;
    f->segment<3>(d1) += 0.5 * L * q;
    f->segment<3>(d2) += 0.5 * L * q;
    f->segment<3>(d1 + 3) += m1;
    f->segment<3>(d2 + 3) -= m1;
  }
}

/* ---- Reader ---- */

bool ReadText(const fs::path& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

bool HeaderInt(const std::string& deck, const std::string& key, int* value) {
  const std::string tag = "** ferro: " + key + " ";
  const size_t p = deck.find(tag);
  if (p == std::string::npos) return false;
  *value = std::atoi(deck.c_str() + p + tag.size());
  return true;
}

/* Fortran E format drops the 'E' of three-digit exponents ("0.123457-100"). */
double ParseFortranReal(const std::string& token, bool* ok) {
  char* end = nullptr;
  double v = std::strtod(token.c_str(), &end);
  if (end != nullptr && *end == '\0' && !token.empty()) {
    *ok = true;
    return v;
  }
  const size_t sign = token.find_last_of("+-");
  if (sign != std::string::npos && sign > 0 && token[sign - 1] != 'E' && token[sign - 1] != 'e') {
    const std::string fixed = token.substr(0, sign) + "E" + token.substr(sign);
    v = std::strtod(fixed.c_str(), &end);
    if (end != nullptr && *end == '\0') {
      *ok = true;
      return v;
    }
  }
  *ok = false;
  return 0.0;
}

/* Reads the displacement block of node set `set` from a .dat into node → (up to 6 values;
   missing trailing values are zero). */
bool ReadDisplacementBlock(const std::string& dat, const std::string& set, std::map<int, Vec6>* values,
                           std::string* message) {
  const std::string header = "displacements (v(i),i=1..ndof) for set " + set + " ";
  const size_t p = dat.find(header);
  if (p == std::string::npos) {
    *message = fmt::format("no displacement block for node set {} in the .dat file", set);
    return false;
  }
  std::istringstream in(dat.substr(dat.find('\n', p) + 1));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string token;
    std::vector<std::string> tokens;
    while (ls >> token) tokens.push_back(token);
    if (tokens.empty()) continue;
    if (tokens[0].find_first_not_of("0123456789") != std::string::npos) break;  // next block
    const int node = std::atoi(tokens[0].c_str());
    Vec6 v = Vec6::Zero();
    for (size_t k = 1; k < tokens.size() && k <= 6; ++k) {
      bool ok = false;
      v[static_cast<int>(k) - 1] = ParseFortranReal(tokens[k], &ok);
      if (!ok) {
        *message = fmt::format("cannot read '{}' for node {} in the .dat file", tokens[k], node);
        return false;
      }
    }
    (*values)[node] = v;
  }
  return true;
}

/* The value of `node` in a block read by ReadDisplacementBlock. */
bool Lookup(const std::map<int, Vec6>& values, int node, const std::string& set, Vec6* v, std::string* message) {
  const auto it = values.find(node);
  if (it == values.end()) {
    *message = fmt::format("ccx node {} is missing from the displacement block of set {} in the .dat file", node, set);
    return false;
  }
  *v = it->second;
  return true;
}

/* ccx's message lines starting with `tag`, each with its indented continuation lines. */
std::string CollectLines(const std::string& log, const std::string& tag) {
  std::istringstream in(log);
  std::string line;
  std::string out;
  bool continuing = false;
  while (std::getline(in, line)) {
    if (line.find(tag) != std::string::npos) {
      out += line + "\n";
      continuing = true;
    } else if (continuing && line.size() > 6 && line.compare(0, 6, "      ") == 0) {
      out += line + "\n";
    } else {
      continuing = false;
    }
  }
  return out;
}

}  // namespace

cosim::ChildExit RunCcxJob(const std::string& ccx, const fs::path& dir, const std::string& job, int threads) {
  const fs::path log_path = dir / (job + ".log");
  std::error_code ec;
  fs::remove(log_path, ec);
  try {
    cosim::ChildOptions options;
    options.log_file = log_path.string();
    options.working_directory = dir.string();
    options.environment = {fmt::format("OMP_NUM_THREADS={}", std::max(1, threads))};
    return cosim::ChildProcess::Spawn(ccx, {"-i", job}, options).Wait();
  } catch (const Error& e) {
    std::ofstream(log_path, std::ios::app) << "*ERROR ferro: " << e.what() << "\n";
    cosim::ChildExit exit;
    exit.exited = true;
    exit.code = 127;
    return exit;
  }
}

namespace {

/* Runs ccx on dir/job.inp; returns false with a message if it fails or prints *ERROR. */
bool RunJob(const fs::path& dir, const std::string& job, const CalculixRunOptions& options, double* seconds,
            std::string* warnings, std::string* message) {
  const fs::path log_path = dir / (job + ".log");
  const auto t0 = std::chrono::steady_clock::now();
  const cosim::ChildExit exit = RunCcxJob(options.ccx, dir, job, std::max(1, options.threads));
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string log;
  ReadText(log_path, &log);
  *warnings += CollectLines(log, "*WARNING");
  const std::string errors = CollectLines(log, "*ERROR");
  if (!exit.ok() || !errors.empty()) {
    *message = fmt::format("ccx failed on {} ({}){}{}; see {}", (dir / (job + ".inp")).string(), exit.Describe(),
                           errors.empty() ? "" : ":\n", errors, log_path.string());
    return false;
  }
  return true;
}

}  // namespace

void WriteCalculixDeck(const fem::Mesh& mesh, const VecX& nodal_loads, const std::optional<Vec3>& gravity_W,
                       const std::string& path) {
  FERRO_THROW_UNLESS(nodal_loads.size() == mesh.num_dofs(),
                     fmt::format("CalculiX deck: expected nodal_loads of dim {} (6 per node), got {}", mesh.num_dofs(),
                                 nodal_loads.size()));
  FERRO_THROW_UNLESS(static_cast<int>(mesh.node_role.size()) == mesh.num_nodes() || mesh.node_role.empty(),
                     "CalculiX deck: node_role and node_p_W differ in size");
  DeckBuilder builder(mesh);
  for (size_t e = 0; e < mesh.beams.size(); ++e) builder.AddBeam(e);
  for (size_t e = 0; e < mesh.springs.size(); ++e) builder.AddSpring(e);
  VecX f = nodal_loads;
  if (gravity_W.has_value()) AddGravity(mesh, *gravity_W, &f);
  const std::string text = builder.Finish(f);
  std::ofstream out(path, std::ios::binary);
  FERRO_THROW_UNLESS(static_cast<bool>(out), fmt::format("CalculiX deck: cannot write {}", path));
  out << text;
  out.close();
  FERRO_THROW_UNLESS(!out.fail(), fmt::format("CalculiX deck: error while writing {}", path));
}

bool IsCalculixAvailable(const std::string& ccx, std::string* version) {
  FILE* pipe = popen((ccx + " -v 2>&1").c_str(), "r");
  if (pipe == nullptr) return false;
  std::string out;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  pclose(pipe);  // `ccx -v` exits with status 201 even when it works.
  const size_t p = out.find("This is Version");
  if (p == std::string::npos) return false;
  if (version != nullptr) {
    std::istringstream in(out.substr(p + 15));
    in >> *version;
  }
  return true;
}

bool RunCalculix(const std::string& deck_path, VecX* u, std::string* message, const CalculixRunOptions& options,
                 CalculixRunReport* report) {
  FERRO_THROW_UNLESS(u != nullptr && message != nullptr, "RunCalculix needs u and message");
  CalculixRunReport local_report;
  CalculixRunReport& rep = report != nullptr ? *report : local_report;
  rep = CalculixRunReport{};
  const fs::path deck = fs::absolute(deck_path);
  if (deck.extension() != ".inp") {
    *message = fmt::format("expected a deck path ending in .inp, got {}", deck_path);
    return false;
  }
  std::string text;
  int n = 0;
  int next_node = 0;
  int next_element = 0;
  if (!ReadText(deck, &text) || !HeaderInt(text, "nodes", &n) || !HeaderInt(text, "next_node", &next_node) ||
      !HeaderInt(text, "next_element", &next_element) || n <= 0) {
    *message = fmt::format("{} is not a deck written by WriteCalculixDeck (its 'ferro:' header lines are missing)",
                           deck.string());
    return false;
  }
  std::string version;
  if (!IsCalculixAvailable(options.ccx, &version)) {
    *message =
        fmt::format("CalculiX '{}' was not found or does not run; hint: apt-get install calculix-ccx", options.ccx);
    return false;
  }
  const fs::path dir = deck.parent_path();
  const std::string job = deck.stem().string();

  // Pass 1: the deck as written.
  if (!RunJob(dir, job, options, &rep.seconds_first_pass, &rep.warnings, message)) return false;
  std::string dat;
  if (!ReadText(dir / (job + ".dat"), &dat)) {
    *message = fmt::format("ccx wrote no {}.dat in {}", job, dir.string());
    return false;
  }
  VecX u1(6 * n);
  {
    std::map<int, Vec6> block;
    if (!ReadDisplacementBlock(dat, "NFERRO", &block, message)) return false;
    for (int i = 0; i < n; ++i) {
      Vec6 v;
      if (!Lookup(block, i + 1, "NFERRO", &v, message)) return false;
      u1.segment<6>(6 * i) = v;
    }
  }
  rep.u_first_pass = u1;
  if (!options.refine) {
    *u = u1;
    return true;
  }

  // Pass 2: plain nodes b fixed at u₁ and d with u_d = u − u_b; ccx prints u − u₁.
  const std::string model_end = "** ferro: end of model data\n";
  const std::string step_end = "** ferro: end of step\n";
  const size_t pm = text.find(model_end);
  const size_t ps = text.find(step_end);
  if (pm == std::string::npos || ps == std::string::npos || ps < pm) {
    *message = fmt::format("{}: the 'ferro: end of ...' marker lines are missing", deck.string());
    return false;
  }
  VecX u_ref(6 * n);
  std::ostringstream block;
  block << "** ferro: refinement pass: nodes b (reference u1) and d (u - u1) for every mesh node\n*NODE\n";
  auto b_node = [&](int i, int h) { return next_node + 4 * i + h; };  // h = 0 translations, 1 rotations
  auto d_node = [&](int i, int h) { return next_node + 4 * i + 2 + h; };
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 4; ++k) block << next_node + 4 * i + k << ",0.,0.,0.\n";
  block << "*ELEMENT,TYPE=SPRING1,ELSET=EFERRODUMMY\n";
  for (int k = 0; k < 4 * n; ++k) block << next_element + k << ',' << next_node + k << '\n';
  block << "*SPRING,ELSET=EFERRODUMMY\n1\n0.\n*NSET,NSET=NFERRODIFF\n";
  for (int i = 0; i < n; ++i) block << d_node(i, 0) << ',' << d_node(i, 1) << ",\n";
  block << "*EQUATION\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 6; ++j)
      block << "3\n"
            << d_node(i, j / 3) << ',' << j % 3 + 1 << ",1.," << i + 1 << ',' << j + 1 << ",-1.," << b_node(i, j / 3)
            << ',' << j % 3 + 1 << ",1.\n";
  block << "*BOUNDARY\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 6; ++j) {
      const std::string v = RefNum(u1[6 * i + j]);
      u_ref[6 * i + j] = std::strtod(v.c_str(), nullptr);
      block << b_node(i, j / 3) << ',' << j % 3 + 1 << ',' << j % 3 + 1 << ',' << v << '\n';
    }
  std::string text2 = text;
  text2.insert(ps, "*NODE PRINT,NSET=NFERRODIFF\nU\n");
  text2.insert(pm, block.str());
  const std::string job2 = job + "_refine";
  {
    std::ofstream out(dir / (job2 + ".inp"), std::ios::binary);
    out << text2;
    if (!out) {
      *message = fmt::format("cannot write {}", (dir / (job2 + ".inp")).string());
      return false;
    }
  }
  if (!RunJob(dir, job2, options, &rep.seconds_second_pass, &rep.warnings, message)) return false;
  if (!ReadText(dir / (job2 + ".dat"), &dat)) {
    *message = fmt::format("ccx wrote no {}.dat in {}", job2, dir.string());
    return false;
  }
  std::map<int, Vec6> diff;
  if (!ReadDisplacementBlock(dat, "NFERRODIFF", &diff, message)) return false;
  VecX result(6 * n);
  for (int i = 0; i < n; ++i) {
    Vec6 dt;
    Vec6 dr;
    if (!Lookup(diff, d_node(i, 0), "NFERRODIFF", &dt, message) ||
        !Lookup(diff, d_node(i, 1), "NFERRODIFF", &dr, message))
      return false;
    result.segment<3>(6 * i) = u_ref.segment<3>(6 * i) + dt.head<3>();
    result.segment<3>(6 * i + 3) = u_ref.segment<3>(6 * i + 3) + dr.head<3>();
  }
  *u = result;
  return true;
}

}  // namespace ferro::calculix
