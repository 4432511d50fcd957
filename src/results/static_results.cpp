#include "results/static_results.h"

#include <fstream>

#include <fmt/format.h>
#include <fmt/os.h>
#include <nlohmann/json.hpp>

#include "common/error.h"

namespace ferro::results {
namespace {

const char* RoleName(fem::NodeRole role) {
  switch (role) {
    case fem::NodeRole::kRailRight: return "rail_right";
    case fem::NodeRole::kRailLeft: return "rail_left";
    case fem::NodeRole::kSleeper: return "sleeper";
    case fem::NodeRole::kOther: return "other";
  }
  return "other";
}

/* Arc length of every node: rail nodes from the rail tables, sleeper nodes from their sleeper. */
std::vector<double> NodeArcLengths(const track::TrackModel& model) {
  std::vector<double> s(static_cast<size_t>(model.mesh().num_nodes()), 0.0);
  for (auto side : {track::RailSide::kRight, track::RailSide::kLeft}) {
    const auto& nodes = model.rail_nodes(side);
    const auto& ss = model.rail_node_s(side);
    for (size_t k = 0; k < nodes.size(); ++k) s[static_cast<size_t>(nodes[k].value)] = ss[k];
  }
  for (const auto& sl : model.sleepers())
    for (auto n : sl.nodes) s[static_cast<size_t>(n.value)] = sl.s;
  return s;
}

nlohmann::json Extreme(const track::TrackModel& model, const track::ExtremeDisplacement& e,
                       const std::vector<double>& s) {
  const auto i = static_cast<size_t>(e.node.value);
  const Vec3& p = model.mesh().node_p_W[i];
  return {{"uz", e.uz}, {"node", e.node.value}, {"s", s[i]}, {"position", {p.x(), p.y(), p.z()}}};
}

std::ofstream OpenOrThrow(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(fmt::format("cannot write '{}'", path));
  out.precision(12);
  return out;
}

}  // namespace

void WriteNodesCsv(const track::TrackModel& model, const VecX& u, const std::string& path) {
  auto out = fmt::output_file(path);
  const auto s = NodeArcLengths(model);
  out.print("id,role,s,x,y,z,ux,uy,uz,rx,ry,rz\n");
  const auto& mesh = model.mesh();
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const auto i = static_cast<size_t>(n);
    const Vec3& p = mesh.node_p_W[i];
    const double* d = u.data() + fem::kDofsPerNode * n;
    out.print("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", n,
              RoleName(mesh.node_role[i]), s[i], p.x(), p.y(), p.z(), d[0], d[1], d[2], d[3], d[4], d[5]);
  }
}

void WriteStaticSummaryJson(const track::TrackModel& model, const track::StaticSolution& solution,
                            const std::string& resolved_config, const std::string& path) {
  const auto s = NodeArcLengths(model);
  nlohmann::json j;
  j["analysis"] = "track-static";
  j["units"] = "SI (m, rad, N, s)";
  j["model"] = {
      {"name", model.spec().name},           {"length", model.length()},
      {"nodes", model.mesh().num_nodes()},   {"dofs", model.mesh().num_dofs()},
      {"beams", model.mesh().beams.size()},  {"springs", model.mesh().springs.size()},
      {"sleepers", model.sleepers().size()}, {"include_gravity", model.spec().static_analysis.include_gravity}};
  auto response = [&](const std::vector<track::LoadedPointResult>& loaded, const track::ExtremeDisplacement& right,
                      const track::ExtremeDisplacement& left, const track::ExtremeDisplacement& sleepers) {
    nlohmann::json r;
    r["max_downward_displacement"] = {{"rail_right", Extreme(model, right, s)},
                                      {"rail_left", Extreme(model, left, s)},
                                      {"sleepers", Extreme(model, sleepers, s)}};
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : loaded) {
      const Vec6& d = p.displacement_W;
      points.push_back({{"name", p.name},
                        {"rail", p.rail == track::RailSide::kLeft ? "left" : "right"},
                        {"s", p.s},
                        {"ux", d[0]},
                        {"uy", d[1]},
                        {"uz", d[2]},
                        {"rx", d[3]},
                        {"ry", d[4]},
                        {"rz", d[5]}});
    }
    r["loaded_points"] = points;
    return r;
  };
  const nlohmann::json total = response(solution.loaded_points, solution.max_down_rail_right,
                                        solution.max_down_rail_left, solution.max_down_sleepers);
  j["max_downward_displacement"] = total["max_downward_displacement"];
  j["loaded_points"] = total["loaded_points"];
  if (solution.loads_only.has_value()) {
    const auto& lo = *solution.loads_only;
    j["loads_only"] = response(lo.loaded_points, lo.max_down_rail_right, lo.max_down_rail_left, lo.max_down_sleepers);
    j["loads_only"]["note"] = "response to the static loads alone (without the self-weight); the system is linear";
  }
  j["relative_residual"] = solution.residual_norm;
  j["timings_s"] = {{"build", solution.timings.build},
                    {"load_vector", solution.timings.load_vector},
                    {"analyse", solution.timings.analyse},
                    {"factorise", solution.timings.factorise},
                    {"solve", solution.timings.solve}};
  j["deformation_scale_factor"] = model.spec().constants.deformation_scale_factor;
  j["resolved_model"] = resolved_config;
  auto out = OpenOrThrow(path);
  out << j.dump(2) << '\n';
}

void WriteTrackVtk(const track::TrackModel& model, const VecX& u, double deformation_scale, const std::string& path) {
  const auto& mesh = model.mesh();
  auto out = fmt::output_file(path);
  const int n = mesh.num_nodes();
  out.print("# vtk DataFile Version 3.0\nFerro flexible track ({}), deformation scale {}\nASCII\n",
            deformation_scale > 0 ? "deformed" : "undeformed", deformation_scale);
  out.print("DATASET UNSTRUCTURED_GRID\nPOINTS {} double\n", n);
  for (int i = 0; i < n; ++i) {
    const Vec3 p = mesh.node_p_W[static_cast<size_t>(i)] + deformation_scale * u.segment<3>(fem::kDofsPerNode * i);
    out.print("{:.9g} {:.9g} {:.9g}\n", p.x(), p.y(), p.z());
  }
  // Beams, and pads that join two nodes (foundation springs to the ground are not drawn).
  std::vector<std::array<int, 3>> cells;  // n1, n2, group
  for (const auto& b : mesh.beams) cells.push_back({b.n1.value, b.n2.value, b.group});
  for (const auto& sp : mesh.springs)
    if (!sp.n2.is_ground()) cells.push_back({sp.n1.value, sp.n2.value, sp.group});
  out.print("CELLS {} {}\n", cells.size(), 3 * cells.size());
  for (const auto& c : cells) out.print("2 {} {}\n", c[0], c[1]);
  out.print("CELL_TYPES {}\n", cells.size());
  for (size_t i = 0; i < cells.size(); ++i) out.print("3\n");
  out.print("CELL_DATA {}\nSCALARS element_group int 1\nLOOKUP_TABLE default\n", cells.size());
  for (const auto& c : cells) out.print("{}\n", c[2]);
  out.print("POINT_DATA {}\nVECTORS displacement double\n", n);
  for (int i = 0; i < n; ++i) {
    const double* d = u.data() + fem::kDofsPerNode * i;
    out.print("{:.9e} {:.9e} {:.9e}\n", d[0], d[1], d[2]);
  }
  out.print("VECTORS rotation double\n");
  for (int i = 0; i < n; ++i) {
    const double* d = u.data() + fem::kDofsPerNode * i;
    out.print("{:.9e} {:.9e} {:.9e}\n", d[3], d[4], d[5]);
  }
  out.print("SCALARS node_role int 1\nLOOKUP_TABLE default\n");
  for (int i = 0; i < n; ++i) out.print("{}\n", static_cast<int>(mesh.node_role[static_cast<size_t>(i)]));
}

}  // namespace ferro::results
