#include "track/track_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "common/error.h"
#include "fem/beam_element.h"
#include "track/irregularities.h"
#include "track/rail_curve.h"

namespace ferro::track {
namespace {

constexpr double kSTolerance = 1e-9;           // m: arc lengths closer than this are one node.
constexpr double kSleeperFitTolerance = 1e-3;  // m: A must equal B + d + C within a millimetre.

fem::BeamSection ToSection(const BeamSectionSpec& spec, const std::string& name) {
  fem::BeamSection s;
  s.E = spec.E;
  s.G = spec.G;
  s.A = spec.A;
  // The local Lz axis is the section's "up" axis, so vertical bending is about Ly.
  s.Iy = spec.I_vertical;
  s.Iz = spec.I_lateral;
  s.J = spec.J_torsion;
  s.density = spec.density;
  s.rayleigh_mass = spec.rayleigh.mass_coefficient;
  s.rayleigh_stiffness = spec.rayleigh.stiffness_coefficient;
  s.name = name;
  return s;
}

/* Arc lengths of the sleepers of one track type [s0, s0 + L]. */
std::vector<double> SleeperPositions(const TrackTypeSpec& type, double s0, double a) {
  std::vector<double> s;
  const double L = type.length;
  double first = 0.0;
  if (type.first_sleeper.has_value()) {
    first = *type.first_sleeper;
  } else {
    // Centred: as many sleepers as whole spacings fit, equal overhang at both ends.
    const int n = std::max(1, static_cast<int>(std::floor(L / a + 1e-9)));
    first = 0.5 * (L - (n - 1) * a);
  }
  for (int i = 0;; ++i) {
    const double si = first + i * a;
    if (si > L + kSTolerance) break;
    s.push_back(s0 + si);
  }
  return s;
}

/* Appends evenly spaced points in (a, b] with elements no longer than h. */
void AppendDivisions(double a, double b, double h, std::vector<double>* s) {
  if (b - a <= kSTolerance) return;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h - 1e-9)));
  for (int k = 1; k <= n; ++k) s->push_back(a + (b - a) * k / n);
}

/* Union–find for the floating-part check. */
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(static_cast<size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  }
  void Unite(int a, int b) { parent[static_cast<size_t>(Find(a))] = Find(b); }
};

Mat3 AverageFrame(const Mat3& A, const Mat3& B) {
  const Vec3 t = (A.col(0) + B.col(0)).normalized();
  Vec3 b = A.col(2) + B.col(2);
  b = (b - b.dot(t) * t).normalized();
  Mat3 R;
  R.col(0) = t;
  R.col(1) = b.cross(t);
  R.col(2) = b;
  return R;
}

const char* kAxisNames[3] = {"x (longitudinal)", "y (lateral)", "z (vertical)"};

}  // namespace

std::optional<TrackModel> TrackModel::Build(const TrackSpec& spec, Diagnostics* diagnostics) {
  FERRO_THROW_UNLESS(diagnostics != nullptr, "Build needs a Diagnostics sink");
  const int errors_before = diagnostics->error_count();
  TrackModel model;
  model.spec_ = spec;
  fem::Mesh& mesh = model.mesh_;
  mesh.group_names = {"rail_right", "rail_left", "sleeper_start", "sleeper_middle", "sleeper_end", "pad", "foundation"};

  if (spec.track_types.empty()) {
    diagnostics->Error(spec.where, "track_types", "expected at least one track type, got none");
    return std::nullopt;
  }
  if (spec.geometry.right.samples.size() < 2 || spec.geometry.left.samples.size() < 2) {
    diagnostics->Error(spec.geometry.where, "geometry", "expected at least two geometry samples per rail");
    return std::nullopt;
  }
  model.curves_ = {RailCurve(spec.geometry.right), RailCurve(spec.geometry.left)};
  const RailCurve& curve_right = model.curves_[0];
  const RailCurve& curve_left = model.curves_[1];

  // 1. Look up every track type's data types (io/ has reported unknown names already; a
  //    spec built in C++ gets the same message here).
  struct ResolvedType {
    const TrackTypeSpec* type;
    const RailTypeSpec* rail;
    const SleeperTypeSpec* sleepers;
    const SleeperGeometrySpec* geometry;
    const FoundationTypeSpec* foundation;
    double s0;
  };
  std::vector<ResolvedType> types;
  double s0 = 0.0;
  for (size_t i = 0; i < spec.track_types.size(); ++i) {
    const TrackTypeSpec& t = spec.track_types[i];
    const std::string key = fmt::format("track_types[{}]", i);
    ResolvedType r{&t, nullptr, nullptr, nullptr, nullptr, s0};
    if (auto it = spec.rail_types.find(t.rail); it != spec.rail_types.end())
      r.rail = &it->second;
    else
      diagnostics->Error(t.where, key + ".rail", fmt::format("rail data type '{}' is not defined", t.rail));
    if (auto it = spec.sleeper_types.find(t.sleepers); it != spec.sleeper_types.end())
      r.sleepers = &it->second;
    else
      diagnostics->Error(t.where, key + ".sleepers", fmt::format("sleepers data type '{}' is not defined", t.sleepers));
    if (auto it = spec.foundation_types.find(t.foundation); it != spec.foundation_types.end())
      r.foundation = &it->second;
    else
      diagnostics->Error(t.where, key + ".foundation",
                         fmt::format("foundations data type '{}' is not defined", t.foundation));
    if (r.sleepers != nullptr) {
      if (auto it = spec.sleeper_geometries.find(r.sleepers->geometry); it != spec.sleeper_geometries.end())
        r.geometry = &it->second;
      else
        diagnostics->Error(r.sleepers->where, fmt::format("sleeper_types.{}.geometry", r.sleepers->name),
                           fmt::format("sleeper geometry '{}' is not defined", r.sleepers->geometry));
      if (r.sleepers->spacing <= 0.0) {
        diagnostics->Error(r.sleepers->where, fmt::format("sleeper_types.{}.spacing", r.sleepers->name),
                           fmt::format("expected a spacing > 0 m, got {}", r.sleepers->spacing));
      }
    }
    if (t.length <= 0.0 || t.refinement_level < 1) {
      diagnostics->Error(
          t.where, key,
          fmt::format("expected length > 0 and refinement_level >= 1, got {} m and {}", t.length, t.refinement_level));
    }
    types.push_back(r);
    s0 += t.length;
  }
  model.length_ = s0;
  const double s_geometry_end = std::min(curve_right.s_end(), curve_left.s_end());
  if (model.length_ > s_geometry_end + 1e-6 || std::max(curve_right.s_begin(), curve_left.s_begin()) > 1e-6) {
    diagnostics->Error(
        spec.geometry.where, "geometry",
        fmt::format("the rail geometry covers s = {} .. {} m, but the track types need 0 .. {} m",
                    std::max(curve_right.s_begin(), curve_left.s_begin()), s_geometry_end, model.length_));
  }
  if (diagnostics->error_count() > errors_before) return std::nullopt;

  // Irregularities: each rail's offset in its own (n, b) directions, added to the
  // design geometry of the nodes below (docs/geometry.md §2.4).
  const IrregularityField irregularities =
      IrregularityField::Build(spec.irregularities, 0.0, model.length_, diagnostics);
  if (diagnostics->error_count() > errors_before) return std::nullopt;
  const RailCurve* design[2] = {&curve_right, &curve_left};
  const auto irregularity_W = [&](int side, double s) -> Vec3 {
    if (irregularities.empty()) return Vec3::Zero();
    const RailOffset o = irregularities.Rail(side, s);
    const Mat3 R = design[side]->Evaluate(s).R_WT;
    return o.lateral * R.col(1) + o.vertical * R.col(2);
  };

  // 2. Sleeper positions and rail node arc lengths, track type by track type.
  std::vector<double> rail_s{0.0};
  std::vector<std::pair<double, size_t>> sleeper_s;  // (s, track type)
  for (size_t i = 0; i < types.size(); ++i) {
    const ResolvedType& r = types[i];
    const double a = r.sleepers->spacing;
    const int per_bay = (r.sleepers->rail_nodes_between_sleepers + 1) * r.type->refinement_level;
    const double h = a / per_bay;
    const std::vector<double> s_sl = SleeperPositions(*r.type, r.s0, a);
    const double s_end = r.s0 + r.type->length;
    if (s_sl.empty()) {
      diagnostics->Error(r.type->where, fmt::format("track_types[{}]", i),
                         fmt::format("no sleeper fits in this track type (length {} m, first sleeper at {} m); "
                                     "expected first_sleeper within [0, length]",
                                     r.type->length, r.type->first_sleeper.value_or(0.0)));
      continue;
    }
    double prev = r.s0;
    bool prev_is_sleeper = false;
    for (double s : s_sl) {
      if (s - prev > kSTolerance) {
        // Bays are divided exactly; overhangs into elements no longer than h.
        if (prev_is_sleeper) {
          for (int k = 1; k <= per_bay; ++k) rail_s.push_back(prev + (s - prev) * k / per_bay);
        } else {
          AppendDivisions(prev, s, h, &rail_s);
        }
      }
      sleeper_s.emplace_back(s, i);
      prev = s;
      prev_is_sleeper = true;
    }
    AppendDivisions(prev, s_end, h, &rail_s);
  }
  if (diagnostics->error_count() > errors_before) return std::nullopt;
  // Merge nodes closer than the tolerance (sleepers on a track-type boundary).
  std::vector<double> merged;
  for (double s : rail_s)
    if (merged.empty() || s - merged.back() > kSTolerance) merged.push_back(s);
  rail_s = std::move(merged);

  // 3. Rail nodes and beams. Beams of a rail take the section of the track type they lie in.
  std::vector<int> rail_section(types.size() * 2);
  for (size_t i = 0; i < types.size(); ++i) {
    const fem::BeamSection sec = ToSection(types[i].rail->section, types[i].rail->name);
    rail_section[i] = static_cast<int>(mesh.beam_sections.size());
    mesh.beam_sections.push_back(sec);
  }
  auto type_of = [&](double s) {
    size_t i = 0;
    while (i + 1 < types.size() && s > types[i + 1].s0 + kSTolerance) ++i;
    return i;
  };
  const RailCurve* curves[2] = {&curve_right, &curve_left};
  for (int side = 0; side < 2; ++side) {
    auto& nodes = model.rail_nodes_[static_cast<size_t>(side)];
    model.rail_node_s_[static_cast<size_t>(side)] = rail_s;
    for (double s : rail_s) {
      nodes.push_back(fem::NodeIndex{mesh.num_nodes()});
      mesh.node_p_W.push_back(curves[side]->Evaluate(s).p_W + irregularity_W(side, s));
      mesh.node_role.push_back(side == 0 ? fem::NodeRole::kRailRight : fem::NodeRole::kRailLeft);
    }
    for (size_t k = 0; k + 1 < rail_s.size(); ++k) {
      const double s_mid = 0.5 * (rail_s[k] + rail_s[k + 1]);
      const size_t ti = type_of(s_mid);
      const RailTypeSpec& rail = *types[ti].rail;
      // The section's up axis is the track normal b tilted about t: the head leans toward the
      // track centre by atan(inclination) (toward −n on the left rail, +n on the right).
      const RailFrame f = curves[side]->Evaluate(s_mid);
      const double angle = std::atan(rail.inclination) * (side == 1 ? 1.0 : -1.0);
      const Vec3 z_ref = std::cos(angle) * f.R_WT.col(2) - std::sin(angle) * f.R_WT.col(1);
      fem::BeamElement beam;
      beam.n1 = nodes[k];
      beam.n2 = nodes[k + 1];
      beam.section = rail_section[ti];
      beam.z_ref_W = z_ref;
      beam.group = side == 0 ? kGroupRailRight : kGroupRailLeft;
      model.rail_beams_[static_cast<size_t>(side)].push_back(static_cast<int>(mesh.beams.size()));
      mesh.beams.push_back(beam);
    }
  }

  // 4. Sleepers, pads and foundations.
  std::vector<std::array<int, 3>> sleeper_sections(types.size());
  for (size_t i = 0; i < types.size(); ++i) {
    const SleeperGeometrySpec& g = *types[i].geometry;
    const BeamSectionSpec* parts[3] = {&g.start, &g.middle, &g.end};
    const char* names[3] = {"start", "middle", "end"};
    for (int p = 0; p < 3; ++p) {
      sleeper_sections[i][static_cast<size_t>(p)] = static_cast<int>(mesh.beam_sections.size());
      mesh.beam_sections.push_back(ToSection(*parts[p], g.name + "." + names[p]));
    }
  }
  std::vector<bool> reported_fit(types.size(), false);
  for (const auto& [s, ti] : sleeper_s) {
    const ResolvedType& r = types[ti];
    const SleeperGeometrySpec& g = *r.geometry;
    const double h = r.rail->centroid_height_above_pad;
    const RailFrame fr = curve_right.Evaluate(s);
    const RailFrame fl = curve_left.Evaluate(s);
    const Vec3 seat_r = fr.p_W - h * fr.R_WT.col(2);
    const Vec3 seat_l = fl.p_W - h * fl.R_WT.col(2);
    const double d = (seat_l - seat_r).norm();
    const double misfit = g.length - (g.rail_to_start + d + g.rail_to_end);
    // Gauge widening moves the rail seats outwards on the same sleeper: the sleeper keeps its
    // length A and both overhangs shrink by half the widening (δ each).
    const double excess = -misfit;  // seat distance beyond the sleeper's nominal A − B − C
    double delta = 0.0;
    if (std::abs(misfit) > kSleeperFitTolerance && spec.geometry.max_gauge_widening > 0.0 && excess > 0.0 &&
        excess <= spec.geometry.max_gauge_widening + kSleeperFitTolerance) {
      delta = 0.5 * excess;
    }
    if (g.rail_to_start - delta <= 0.0 || g.rail_to_end - delta <= 0.0 ||
        (delta == 0.0 && std::abs(misfit) > kSleeperFitTolerance)) {
      if (!reported_fit[ti]) {
        diagnostics->Error(
            g.where, fmt::format("sleeper_geometries.{}", g.name),
            fmt::format("the rails do not sit on the sleeper at s = {:.3f} m: rail-seat distance d = {:.4f} m, "
                        "rail_to_start B = {} m, rail_to_end C = {} m, so B + d + C = {:.4f} m; expected "
                        "B > 0, C > 0 and B + d + C = length A = {} m (within {} m); hint: check the rail "
                        "geometry's rail distance and the sleeper's A, B, C",
                        s, d, g.rail_to_start, g.rail_to_end, g.rail_to_start + d + g.rail_to_end, g.length,
                        kSleeperFitTolerance));
        reported_fit[ti] = true;
      }
      continue;
    }
    const Vec3 e = (seat_l - seat_r) / d;
    const Mat3 R_WT = AverageFrame(fr.R_WT, fl.R_WT);
    // Sleeper stations from start to end: (position, segment of the element that follows).
    std::vector<std::pair<Vec3, int>> stations;
    const int counts[3] = {g.start_intermediate_nodes, g.middle_intermediate_nodes, g.end_intermediate_nodes};
    const Vec3 points[4] = {seat_r - (g.rail_to_start - delta) * e, seat_r, seat_l,
                            seat_l + (g.rail_to_end - delta) * e};
    for (int p = 0; p < 3; ++p) {
      const int n = counts[p] + 1;
      for (int k = 0; k < n; ++k) stations.emplace_back(points[p] + (points[p + 1] - points[p]) * (double(k) / n), p);
    }
    stations.emplace_back(points[3], -1);
    SleeperInfo info;
    info.s = s;
    // With irregularities the sleeper follows its rails: each node moves by the offsets of the
    // two seats interpolated linearly along the sleeper (extrapolated over the overhangs), so it
    // stays straight, the pads keep zero length, a cross-level tilts it and a gauge deviation
    // stretches it.
    const Vec3 u_right = irregularity_W(0, s);
    const Vec3 u_left = irregularity_W(1, s);
    for (const auto& st : stations) {
      const double lambda = (st.first - seat_r).dot(e) / d;
      info.nodes.push_back(fem::NodeIndex{mesh.num_nodes()});
      mesh.node_p_W.push_back(st.first + (1.0 - lambda) * u_right + lambda * u_left);
      mesh.node_role.push_back(fem::NodeRole::kSleeper);
    }
    info.seat_right = info.nodes[static_cast<size_t>(counts[0] + 1)];
    info.seat_left = info.nodes[static_cast<size_t>(counts[0] + 1 + counts[1] + 1)];
    for (size_t k = 0; k + 1 < stations.size(); ++k) {
      fem::BeamElement beam;
      beam.n1 = info.nodes[k];
      beam.n2 = info.nodes[k + 1];
      const int part = stations[k].second;
      beam.section = sleeper_sections[ti][static_cast<size_t>(part)];
      beam.z_ref_W = R_WT.col(2);
      beam.group = kGroupSleeperStart + part;
      mesh.beams.push_back(beam);
    }
    // Rail nodes above the seats: the rail has a node at every sleeper.
    // (info.s, not the structured binding s: clang before 16 cannot capture a binding.)
    auto rail_node_at = [&](int side) {
      const auto& ss = model.rail_node_s_[static_cast<size_t>(side)];
      const auto it = std::lower_bound(ss.begin(), ss.end(), info.s - kSTolerance);
      FERRO_DEMAND(it != ss.end() && std::abs(*it - info.s) <= kSTolerance);
      return model.rail_nodes_[static_cast<size_t>(side)][static_cast<size_t>(it - ss.begin())];
    };
    info.rail_right = rail_node_at(0);
    info.rail_left = rail_node_at(1);
    const RailFrame* frames[2] = {&fr, &fl};
    const fem::NodeIndex seats[2] = {info.seat_right, info.seat_left};
    const fem::NodeIndex rails[2] = {info.rail_right, info.rail_left};
    for (int side = 0; side < 2; ++side) {
      fem::SpringElement pad;
      pad.n1 = rails[side];
      pad.n2 = seats[side];
      pad.offset1_W = -h * frames[side]->R_WT.col(2);
      pad.R_WS = frames[side]->R_WT;
      pad.stiffness = r.sleepers->pad.stiffness;
      pad.damping = r.sleepers->pad.damping;
      pad.group = kGroupPad;
      mesh.springs.push_back(pad);
    }
    for (fem::NodeIndex n : info.nodes) {
      fem::SpringElement support;
      support.n1 = n;
      support.n2 = fem::kGround;
      support.R_WS = R_WT;
      support.stiffness = r.foundation->support.stiffness;
      support.damping = r.foundation->support.damping;
      support.group = kGroupFoundation;
      mesh.springs.push_back(support);
    }
    model.sleepers_.push_back(std::move(info));
  }
  if (diagnostics->error_count() > errors_before) return std::nullopt;

  // 5. Floating parts: in each translation direction, every connected part must reach the
  //    ground through springs that are stiff in that direction. (Rotations are then held by
  //    translational springs at distinct points, or the factorisation reports the mechanism.)
  for (int axis = 0; axis < 3; ++axis) {
    DisjointSets sets(mesh.num_nodes() + 1);
    const int ground = mesh.num_nodes();
    for (const auto& b : mesh.beams) sets.Unite(b.n1.value, b.n2.value);
    for (const auto& sp : mesh.springs) {
      // A spring transmits force along a world axis if it is stiff along a spring axis
      // that is not orthogonal to it.
      double k_axis = 0.0;
      for (int j = 0; j < 3; ++j) k_axis += sp.stiffness[j] * std::abs(sp.R_WS(axis, j));
      if (k_axis <= 0.0) continue;
      sets.Unite(sp.n1.value, sp.n2.is_ground() ? ground : sp.n2.value);
    }
    bool rail_floats = false;
    bool sleeper_floats = false;
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      if (sets.Find(n) == sets.Find(ground)) continue;
      if (mesh.node_role[static_cast<size_t>(n)] == fem::NodeRole::kSleeper)
        sleeper_floats = true;
      else
        rail_floats = true;
    }
    if (sleeper_floats) {
      const FoundationTypeSpec& f = *types.front().foundation;
      diagnostics->Error(f.support.where, fmt::format("foundation_types.{}.stiffness", f.name),
                         fmt::format("the sleepers are not supported in {}: the mesh has a floating part; expected "
                                     "a foundation stiffness > 0 in that direction, got 0",
                                     kAxisNames[axis]));
    } else if (rail_floats) {
      const SleeperTypeSpec& st = *types.front().sleepers;
      diagnostics->Error(st.pad.where, fmt::format("sleeper_types.{}.pad.stiffness", st.name),
                         fmt::format("the rails are not held in {}: the mesh has a floating part; expected a pad "
                                     "stiffness > 0 in that direction, got 0",
                                     kAxisNames[axis]));
    }
  }
  if (diagnostics->error_count() > errors_before) return std::nullopt;

  // 6. Assembly and gravity.
  fem::DampingOptions damping;
  damping.global = spec.damping.mode == DampingMode::kGlobal;
  damping.global_mass_coefficient = spec.damping.global.mass_coefficient;
  damping.global_stiffness_coefficient = spec.damping.global.stiffness_coefficient;
  model.system_ = fem::AssembleSystem(mesh, damping,
                                      spec.dynamic_analysis.mass_matrix == MassMatrixChoice::kLumped
                                          ? fem::MassMatrixKind::kLumped
                                          : fem::MassMatrixKind::kConsistent);
  model.gravity_load_ = fem::AssembleGravityLoad(mesh, Vec3(0.0, 0.0, -spec.constants.gravity));
  return model;
}

const std::vector<fem::NodeIndex>& TrackModel::rail_nodes(RailSide side) const {
  return rail_nodes_[side == RailSide::kRight ? 0 : 1];
}
const std::vector<double>& TrackModel::rail_node_s(RailSide side) const {
  return rail_node_s_[side == RailSide::kRight ? 0 : 1];
}
const std::vector<int>& TrackModel::rail_beams(RailSide side) const {
  return rail_beams_[side == RailSide::kRight ? 0 : 1];
}

RailPoint TrackModel::LocateOnRail(RailSide side, double s) const {
  const auto& ss = rail_node_s(side);
  FERRO_THROW_UNLESS(s >= ss.front() - kSTolerance && s <= ss.back() + kSTolerance,
                     fmt::format("s = {} m is outside the rail (0 .. {} m)", s, ss.back()));
  auto it = std::upper_bound(ss.begin(), ss.end(), s);
  size_t k = static_cast<size_t>(std::distance(ss.begin(), it));
  k = std::clamp<size_t>(k, 1, ss.size() - 1) - 1;
  RailPoint p;
  p.beam = rail_beams(side)[k];
  p.xi = std::clamp((s - ss[k]) / (ss[k + 1] - ss[k]), 0.0, 1.0);
  p.s = s;
  p.R_WT = curves_[side == RailSide::kRight ? 0 : 1].Evaluate(s).R_WT;
  return p;
}

void TrackModel::AddPointLoad(const RailPoint& point, const Vec3& force_T, const Vec3& moment_T, VecX* F) const {
  const fem::BeamElement& b = mesh_.beams[static_cast<size_t>(point.beam)];
  const Vec12 fe = fem::CalcBeamPointLoad(mesh_.node_p_W[static_cast<size_t>(b.n1.value)],
                                          mesh_.node_p_W[static_cast<size_t>(b.n2.value)], b.z_ref_W, point.xi,
                                          point.R_WT * force_T, point.R_WT * moment_T);
  const auto d = fem::ElementDofs(b.n1, b.n2);
  for (int k = 0; k < 12; ++k) (*F)[d[static_cast<size_t>(k)]] += fe[k];
}

Vec6 TrackModel::SampleRail(const RailPoint& point, const VecX& u) const {
  const fem::BeamElement& b = mesh_.beams[static_cast<size_t>(point.beam)];
  const auto d = fem::ElementDofs(b.n1, b.n2);
  Vec12 q;
  for (int k = 0; k < 12; ++k) q[k] = u[d[static_cast<size_t>(k)]];
  return fem::CalcBeamInterpolation(mesh_.node_p_W[static_cast<size_t>(b.n1.value)],
                                    mesh_.node_p_W[static_cast<size_t>(b.n2.value)], b.z_ref_W, point.xi, q);
}

}  // namespace ferro::track
