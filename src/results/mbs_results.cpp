#include "results/mbs_results.h"

#include <filesystem>

#include <fmt/format.h>

#include "common/error.h"
#include "math/rotation.h"

namespace ferro::results {
namespace {

namespace fs = std::filesystem;
namespace mb = ferro::multibody;

void Close(std::FILE** f) {
  if (*f != nullptr) std::fclose(*f);
  *f = nullptr;
}

/* Escapes a string for JSON. */
std::string JsonString(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 16);
  out.push_back('"');
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(c);
    } else if (c == '\n') {
      out.append("\\n");
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out.push_back(' ');
    } else {
      out.push_back(c);
    }
  }
  out.push_back('"');
  return out;
}

}  // namespace

MbsResultWriter::MbsResultWriter(const mb::Model& model, const std::string& out_dir, int vtk_every, ResultFileMode mode)
    : model_(model), dir_(out_dir), vtk_every_(vtk_every) {
  fs::create_directories(dir_);  // the writer owns its folder (e.g. a run's vehicle/)
  bodies_ = OpenResultFile((fs::path(dir_) / "bodies.csv").string(), mode);
  forces_ = OpenResultFile((fs::path(dir_) / "forces.csv").string(), mode);
  joints_ = OpenResultFile((fs::path(dir_) / "joints.csv").string(), mode);
  energy_ = OpenResultFile((fs::path(dir_) / "energy.csv").string(), mode);
  if (vtk_every_ > 0) fs::create_directories(fs::path(dir_) / "vtk");
  if (mode == ResultFileMode::kAppend) return;  // the headers are there
  std::fputs("t", bodies_);
  for (const auto& b : model.bodies)
    for (const char* c : {"x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "wx", "wy", "wz", "ax", "ay", "az",
                          "alphax", "alphay", "alphaz"})
      std::fprintf(bodies_, ",%s.%s", b.name.c_str(), c);
  std::fputs("\n", bodies_);
  std::fputs("t", forces_);
  for (const auto& e : model.elements)
    for (const char* c : {"force", "deflection", "energy", "power"}) std::fprintf(forces_, ",%s.%s", e.name.c_str(), c);
  std::fputs("\n", forces_);
  std::fputs("t", joints_);
  for (const auto& j : model.joints)
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) std::fprintf(joints_, ",%s.%s", j.name.c_str(), c);
  std::fputs("\n", joints_);
  std::fprintf(energy_, "t,kinetic,gravity,elastic,total,dissipated,external_work,balance,constraint_violation\n");
}

MbsResultWriter::~MbsResultWriter() {
  Close(&bodies_);
  Close(&forces_);
  Close(&joints_);
  Close(&energy_);
}

namespace {
constexpr const char* kMbsFiles[4] = {"bodies.csv", "forces.csv", "joints.csv", "energy.csv"};
}  // namespace

void MbsResultWriter::SaveState(const std::string& prefix, StateArchive* a) const {
  std::FILE* const files[4] = {bodies_, forces_, joints_, energy_};
  for (int i = 0; i < 4; ++i) a->PutInteger(prefix + "size." + kMbsFiles[i], ResultFileSize(files[i]));
  a->PutInteger(prefix + "samples", samples_);
  std::vector<double> vtk_times;
  std::string vtk_names;
  for (const auto& [t, name] : vtk_files_) {
    vtk_times.push_back(t);
    vtk_names += name + "\n";
  }
  a->PutDoubleList(prefix + "vtk_times", vtk_times);
  a->PutText(prefix + "vtk_names", vtk_names);
  a->PutNumber(prefix + "first_balance", first_balance_);
  a->PutNumber(prefix + "max_balance_drift", max_balance_drift_);
  a->PutNumber(prefix + "max_violation", max_violation_);
  a->PutNumber(prefix + "last_t", last_t_);
}

void MbsResultWriter::RestoreState(const std::string& prefix, const StateArchive& a) {
  std::FILE* files[4] = {bodies_, forces_, joints_, energy_};
  for (int i = 0; i < 4; ++i)
    CutResultFile(files[i], a.Integer(prefix + "size." + kMbsFiles[i]), (fs::path(dir_) / kMbsFiles[i]).string());
  samples_ = static_cast<int>(a.Integer(prefix + "samples"));
  const std::vector<double> vtk_times = a.DoubleList(prefix + "vtk_times");
  const std::string& names = a.Text(prefix + "vtk_names");
  vtk_files_.clear();
  size_t start = 0;
  for (double t : vtk_times) {
    const size_t end = names.find('\n', start);
    FERRO_THROW_UNLESS(end != std::string::npos, "checkpoint: fewer VTK file names than times");
    vtk_files_.push_back({t, names.substr(start, end - start)});
    start = end + 1;
  }
  first_balance_ = a.Number(prefix + "first_balance");
  max_balance_drift_ = a.Number(prefix + "max_balance_drift");
  max_violation_ = a.Number(prefix + "max_violation");
  last_t_ = a.Number(prefix + "last_t");
}

void MbsResultWriter::Write(const mb::OutputSample& s) { Write(s, vtk_every_ > 0 && samples_ % vtk_every_ == 0); }

void MbsResultWriter::Write(const mb::OutputSample& s, bool vtk_frame) {
  const mb::State& st = *s.state;
  const mb::Workspace& ws = *s.workspace;
  const double t = st.t;
  std::string line = fmt::format("{:.9g}", t);
  for (int i = 0; i < model_.num_bodies(); ++i) {
    const mb::BodyIndex b{i};
    const Mat3& R = ws.R_WB[i];
    const Vec3 rpy = math::RollPitchYawFromRotation(R);
    const Vec3 w_W = R * mb::AngularVelocity(st.v, b);
    const Vec3 alpha_W = R * mb::Angular(ws.vdot, b);
    const Vec3 p = mb::Position(st.q, b), v = mb::Velocity(st.v, b), a = mb::Linear(ws.vdot, b);
    line += fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", p[0], p[1], p[2], rpy[0], rpy[1], rpy[2]);
    line += fmt::format(",{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}", v[0], v[1], v[2], w_W[0], w_W[1], w_W[2]);
    line +=
        fmt::format(",{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}", a[0], a[1], a[2], alpha_W[0], alpha_W[1], alpha_W[2]);
  }
  std::fprintf(bodies_, "%s\n", line.c_str());
  line = fmt::format("{:.9g}", t);
  for (const auto& f : ws.forces)
    line += fmt::format(",{:.8g},{:.8g},{:.8g},{:.8g}", f.force, f.deflection, f.energy, f.dissipated_power);
  std::fprintf(forces_, "%s\n", line.c_str());
  line = fmt::format("{:.9g}", t);
  for (const auto& r : *s.reactions)
    line += fmt::format(",{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}", r.f_W[0], r.f_W[1], r.f_W[2], r.t_W[0], r.t_W[1],
                        r.t_W[2]);
  std::fprintf(joints_, "%s\n", line.c_str());
  const double balance = s.energy.total() + s.dissipated - s.external_work;
  const double violation = ws.phi.size() > 0 ? ws.phi.cwiseAbs().maxCoeff() : 0.0;
  if (samples_ == 0) first_balance_ = balance;
  max_balance_drift_ = std::max(max_balance_drift_, std::abs(balance - first_balance_));
  max_violation_ = std::max(max_violation_, violation);
  std::fprintf(energy_, "%.9g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.4g\n", t, s.energy.kinetic, s.energy.gravity,
               s.energy.elastic, s.energy.total(), s.dissipated, s.external_work, balance, violation);
  for (std::FILE* f : {bodies_, forces_, joints_, energy_}) std::fflush(f);
  if (vtk_every_ > 0 && vtk_frame) {
    const std::string name = fmt::format("vtk/mbs_{:05d}.vtk", static_cast<int>(vtk_files_.size()));
    WriteVtk(s, (fs::path(dir_) / name).string());
    vtk_files_.push_back({t, name});
  }
  last_t_ = t;
  ++samples_;
}

void MbsResultWriter::WriteVtk(const mb::OutputSample& s, const std::string& path) const {
  std::FILE* f = OpenResultFile(path, ResultFileMode::kNew);
  const int n = model_.num_bodies();
  const int ne = static_cast<int>(model_.elements.size());
  std::fprintf(f, "# vtk DataFile Version 3.0\nferro mbs t = %.9g s\nASCII\nDATASET POLYDATA\n", s.state->t);
  std::fprintf(f, "POINTS %d double\n", 8 * n + 2 * ne);
  for (int b = 0; b < n; ++b) {
    const Vec3 half = 0.5 * model_.bodies[b].box_size;
    const Mat3& R = s.workspace->R_WB[b];
    const Vec3 p = mb::Position(s.state->q, mb::BodyIndex{b});
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1 ? 1 : -1) * half[0], (c & 2 ? 1 : -1) * half[1], (c & 4 ? 1 : -1) * half[2]);
      const Vec3 x = p + R * corner;
      std::fprintf(f, "%.7g %.7g %.7g\n", x[0], x[1], x[2]);
    }
  }
  for (const auto& e : s.workspace->forces)
    std::fprintf(f, "%.7g %.7g %.7g\n%.7g %.7g %.7g\n", e.p_i_W[0], e.p_i_W[1], e.p_i_W[2], e.p_j_W[0], e.p_j_W[1],
                 e.p_j_W[2]);
  /* VTK orders polydata cells as vertices, lines, polygons, strips: lines come first in the
     cell data whatever the order of the sections. */
  if (ne > 0) {
    std::fprintf(f, "LINES %d %d\n", ne, 3 * ne);
    for (int e = 0; e < ne; ++e) std::fprintf(f, "2 %d %d\n", 8 * n + 2 * e, 8 * n + 2 * e + 1);
  }
  static const int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::fprintf(f, "POLYGONS %d %d\n", 6 * n, 30 * n);
  for (int b = 0; b < n; ++b)
    for (const auto& face : kFaces)
      std::fprintf(f, "4 %d %d %d %d\n", 8 * b + face[0], 8 * b + face[1], 8 * b + face[2], 8 * b + face[3]);
  std::fprintf(f, "CELL_DATA %d\nSCALARS body_id int 1\nLOOKUP_TABLE default\n", 6 * n + ne);
  for (int e = 0; e < ne; ++e) std::fprintf(f, "-1\n");
  for (int b = 0; b < n; ++b)
    for (int k = 0; k < 6; ++k) std::fprintf(f, "%d\n", b);
  std::fprintf(f, "SCALARS element_force double 1\nLOOKUP_TABLE default\n");
  for (const auto& e : s.workspace->forces) std::fprintf(f, "%.7g\n", e.force);
  for (int k = 0; k < 6 * n; ++k) std::fprintf(f, "0\n");
  std::fclose(f);
}

void MbsResultWriter::Finish(const std::string& resolved_yaml, const std::string& extra_json) {
  if (vtk_every_ > 0) {
    std::FILE* pvd = OpenResultFile((fs::path(dir_) / "mbs.pvd").string(), ResultFileMode::kNew);
    std::fprintf(pvd, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n");
    for (const auto& [t, name] : vtk_files_)
      std::fprintf(pvd, "    <DataSet timestep=\"%.9g\" part=\"0\" file=\"%s\"/>\n", t, name.c_str());
    std::fprintf(pvd, "  </Collection>\n</VTKFile>\n");
    std::fclose(pvd);
  }
  std::FILE* js = OpenResultFile((fs::path(dir_) / "summary.json").string(), ResultFileMode::kNew);
  std::string body = fmt::format(
      "{{\n  \"bodies\": {},\n  \"joints\": {},\n  \"constraint_equations\": {},\n  \"force_elements\": {},\n"
      "  \"samples\": {},\n  \"t_final_s\": {:.9g},\n  \"max_energy_balance_drift_J\": {:.6g},\n"
      "  \"max_constraint_violation\": {:.6g},\n  \"resolved\": {}",
      model_.num_bodies(), model_.joints.size(), model_.num_constraints(), model_.elements.size(), samples_, last_t_,
      max_balance_drift_, max_violation_, JsonString(resolved_yaml));
  if (!extra_json.empty()) body += ",\n  " + extra_json;
  std::fprintf(js, "%s\n}\n", body.c_str());
  std::fclose(js);
  Close(&bodies_);
  Close(&forces_);
  Close(&joints_);
  Close(&energy_);
}

}  // namespace ferro::results
