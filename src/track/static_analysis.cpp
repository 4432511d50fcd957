#include "track/static_analysis.h"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"
#include "fem/beam_element.h"
#include "fem/sparse_cholesky.h"

namespace ferro::track {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

const char* kDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

ExtremeDisplacement MostDownward(const TrackModel& model, const VecX& u, fem::NodeRole role) {
  ExtremeDisplacement e;
  const auto& roles = model.mesh().node_role;
  for (int n = 0; n < model.mesh().num_nodes(); ++n) {
    if (roles[static_cast<size_t>(n)] != role) continue;
    const double uz = u[fem::kDofsPerNode * n + 2];
    if (e.node.is_ground() || uz < e.uz) {
      e.node = fem::NodeIndex{n};
      e.uz = uz;
    }
  }
  return e;
}

/* Displacements under the loads and the extremes of a displacement field. */
StaticResponse EvaluateResponse(const TrackModel& model, const VecX& u) {
  const TrackSpec& spec = model.spec();
  const fem::Mesh& mesh = model.mesh();
  StaticResponse out;
  for (const StaticLoadSpec& load : spec.static_loads) {
    LoadedPointResult r;
    r.name = load.name;
    r.rail = load.rail;
    r.s = load.s;
    const RailPoint at = model.LocateOnRail(load.rail, load.s);
    r.displacement_W = model.SampleRail(at, u);
    // Inside an element the exact field adds the clamped-beam response to every force on
    // that element (the nodal values are exact; the cubic interpolation alone is not).
    const fem::BeamElement& beam = mesh.beams[static_cast<size_t>(at.beam)];
    for (const StaticLoadSpec& other : spec.static_loads) {
      if (other.rail != load.rail) continue;
      const RailPoint q = model.LocateOnRail(other.rail, other.s);
      if (q.beam != at.beam) continue;
      r.displacement_W += fem::CalcClampedBeamPointForceResponse(
          mesh.beam_sections[static_cast<size_t>(beam.section)], mesh.node_p_W[static_cast<size_t>(beam.n1.value)],
          mesh.node_p_W[static_cast<size_t>(beam.n2.value)], beam.z_ref_W, q.xi, q.R_WT * other.force_T, at.xi);
    }
    out.loaded_points.push_back(r);
  }
  out.max_down_rail_right = MostDownward(model, u, fem::NodeRole::kRailRight);
  out.max_down_rail_left = MostDownward(model, u, fem::NodeRole::kRailLeft);
  out.max_down_sleepers = MostDownward(model, u, fem::NodeRole::kSleeper);
  return out;
}

}  // namespace

StaticSolution SolveStatic(const TrackModel& model) {
  const TrackSpec& spec = model.spec();
  StaticSolution out;
  auto t0 = Clock::now();
  out.f = VecX::Zero(model.mesh().num_dofs());
  if (spec.static_analysis.include_gravity) out.f += model.gravity_load();
  for (const StaticLoadSpec& load : spec.static_loads) {
    model.AddPointLoad(model.LocateOnRail(load.rail, load.s), load.force_T, load.moment_T, &out.f);
  }
  auto t1 = Clock::now();
  out.timings.load_vector = Seconds(t0, t1);

  fem::SparseCholesky llt;
  llt.Analyse(model.system().K);
  auto t2 = Clock::now();
  out.timings.analyse = Seconds(t1, t2);
  const bool ok = llt.Factorise(model.system().K);
  auto t3 = Clock::now();
  out.timings.factorise = Seconds(t2, t3);
  if (!ok) {
    // A mechanism is a fault of the model: report it at the data type that should hold it.
    const int col = llt.failed_column();
    std::string where = "an unknown DOF";
    SourceLocation at = spec.where;
    std::string key = "track_types";
    if (col >= 0) {
      const int node = col / fem::kDofsPerNode;
      const auto role = model.mesh().node_role[static_cast<size_t>(node)];
      const Vec3& p = model.mesh().node_p_W[static_cast<size_t>(node)];
      const char* roles[4] = {"rail_right", "rail_left", "sleeper", "other"};
      where = fmt::format("node {} ({}) at ({:.3f}, {:.3f}, {:.3f}) m, DOF {}", node, roles[static_cast<int>(role)],
                          p.x(), p.y(), p.z(), kDofNames[col % 6]);
      if (!spec.track_types.empty()) {
        const TrackTypeSpec& type = spec.track_types.front();
        if (role == fem::NodeRole::kSleeper && spec.foundation_types.count(type.foundation) > 0) {
          at = spec.foundation_types.at(type.foundation).support.where;
          key = fmt::format("foundation_types.{}.stiffness", type.foundation);
        } else if (spec.sleeper_types.count(type.sleepers) > 0) {
          at = spec.sleeper_types.at(type.sleepers).pad.where;
          key = fmt::format("sleeper_types.{}.pad.stiffness", type.sleepers);
        }
      }
    }
    Diagnostics diagnostics;
    diagnostics.Error(at, key,
                      fmt::format("the track is a mechanism: the stiffness matrix is not positive definite "
                                  "(CHOLMOD stopped at {}); expected pads and foundations that hold every "
                                  "rotation and translation; hint: a rotational or torsional stiffness of 0 "
                                  "leaves a sleeper or rail free to turn",
                                  where));
    diagnostics.ThrowIfErrors();
  }
  llt.Solve(out.f, &out.u);
  auto t4 = Clock::now();
  out.timings.solve = Seconds(t3, t4);
  if (!out.u.allFinite()) throw NumericalError("static analysis: the solution has non-finite values");
  const double fnorm = out.f.norm();
  out.residual_norm = fnorm > 0.0 ? (model.system().K * out.u - out.f).norm() / fnorm : 0.0;

  StaticResponse total = EvaluateResponse(model, out.u);
  out.loaded_points = std::move(total.loaded_points);
  out.max_down_rail_right = total.max_down_rail_right;
  out.max_down_rail_left = total.max_down_rail_left;
  out.max_down_sleepers = total.max_down_sleepers;
  if (spec.static_analysis.include_gravity) {
    VecX u_loads;
    llt.Solve(out.f - model.gravity_load(), &u_loads);
    out.loads_only = EvaluateResponse(model, u_loads);
  }
  return out;
}

}  // namespace ferro::track
