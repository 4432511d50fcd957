// The paper's validation track (§7, Tables 9–12, read as in docs/model-format.md) solved by Ferro
// (track::SolveStatic) and by CalculiX 2.20 on the same mesh and loads, compared at EVERY node
// and DOF. The paper compared with ANSYS BEAM4 and reports 0.04 % maximum relative error.
//
// The track is 60 m long here (the load's influence length is ≈ 10 m; the end effects at 30 m
// from the load are below 1e-12 of the peak); the full 500 m track runs too (FERRO_CALCULIX_FULL=0 skips it)
// (tests/data/calculix/README.md records its numbers and the command).
//
// Tolerance kTrackTol, relative to the largest |uz| (translations) and to the largest |θ|
// (rotations). Both codes are exact Euler–Bernoulli at the nodes for nodal loads and for the
// consistent uniform load (cubic Hermite elements), with the same pads and foundations, so the
// only differences are: (1) ccx's U1 shear flexibility Φ ≈ 1e-15 (κ chosen by the writer);
// (2) the refined readback, ≈ 14 significant digits; (3) the round-off of two different sparse
// factorisations (CHOLMOD, SPOOLES) of a K whose stiffnesses span 8.5e9 (pads, rotation) to
// 4.8e6 N/m (foundation): bounded by cond(K)·ε, in practice ≈ 1e-11 here. 1e-9 is therefore a
// round-off-level tolerance: any modelling difference (a frame axis, an offset, a missing
// moment of the gravity load, a spring on the wrong DOF) is ≥ 1e-4 of the peak.
// FERRO_TOL_SCALE multiplies it (0 prints the true differences and fails).

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../common/calculix_required.h"
#include "../common/tolerance.h"

#include "../track/paper_validation_spec.h"
#include "ferro_and_calculix_static.h"
#include "calculix/calculix_deck.h"
#include "track/static_analysis.h"
#include "track/track_model.h"

namespace ferro::calculix {
namespace {

namespace fs = std::filesystem;

using test::TolScale;
constexpr double kTrackTol = 1e-9;

struct Agreement {
  double max_abs_translation{0.0};  // m
  double max_abs_rotation{0.0};     // rad
  double max_rel_uz{0.0};           // relative to max |uz|
  double max_rel_translation{0.0};  // any translation, relative to max |uz|
  double max_rel_rotation{0.0};     // relative to max |θ|
  double max_uz{0.0};
  double first_pass_rel_uz{0.0};  // the 7-digit .dat alone
  double seconds_first{0.0};      // ccx wall time of the plain pass, s
  double seconds_second{0.0};     // ccx wall time of the refinement pass, s
  int n_nodes{0};
};

Agreement Compare(const VecX& u_ferro, const VecX& u_ccx, const VecX& u_first) {
  Agreement a;
  const int n = static_cast<int>(u_ferro.size() / 6);
  a.n_nodes = n;
  double max_rot = 0.0;
  for (int i = 0; i < n; ++i) {
    a.max_uz = std::max(a.max_uz, std::abs(u_ferro[6 * i + 2]));
    max_rot = std::max(max_rot, u_ferro.segment<3>(6 * i + 3).cwiseAbs().maxCoeff());
  }
  for (int i = 0; i < n; ++i) {
    const Vec6 d = u_ccx.segment<6>(6 * i) - u_ferro.segment<6>(6 * i);
    a.max_abs_translation = std::max(a.max_abs_translation, d.head<3>().cwiseAbs().maxCoeff());
    a.max_abs_rotation = std::max(a.max_abs_rotation, d.tail<3>().cwiseAbs().maxCoeff());
    a.max_rel_uz = std::max(a.max_rel_uz, std::abs(d[2]) / a.max_uz);
    a.first_pass_rel_uz = std::max(a.first_pass_rel_uz, std::abs(u_first[6 * i + 2] - u_ferro[6 * i + 2]) / a.max_uz);
  }
  a.max_rel_translation = a.max_abs_translation / a.max_uz;
  a.max_rel_rotation = a.max_abs_rotation / max_rot;
  return a;
}

/* Solves the spec with Ferro and with ccx and compares every nodal DOF. */
Agreement SolveBothAndCompare(const track::TrackSpec& spec, const std::string& name) {
  const std::optional<testing::StaticPair> both = testing::SolveWithFerroAndCalculix(spec, "track", name, kTrackTol);
  if (!both) return {};
  const std::optional<track::TrackModel>& model = both->model;
  const track::StaticSolution& sol = both->ferro;
  const VecX& u = both->ccx;
  const CalculixRunReport& report = both->report;
  Agreement a = Compare(sol.u, u, report.u_first_pass);
  a.seconds_first = report.seconds_first_pass;
  a.seconds_second = report.seconds_second_pass;
  std::cout << fmt::format(
      "[ ccx agreement ] {:<24} nodes {:>6}  max|uz| {:.6e} m  max abs err: transl {:.2e} m, rot {:.2e} rad;  "
      "max rel err: uz {:.2e}, transl {:.2e}, rot {:.2e};  first pass (7 digits) uz {:.2e};  "
      "ccx {:.2f} s + {:.2f} s\n",
      name, a.n_nodes, a.max_uz, a.max_abs_translation, a.max_abs_rotation, a.max_rel_uz, a.max_rel_translation,
      a.max_rel_rotation, a.first_pass_rel_uz, a.seconds_first, a.seconds_second);
  // The loaded node of the left rail (the loads sit on rail nodes in every variant).
  const auto& s_left = model->rail_node_s(track::RailSide::kLeft);
  const double s_load = spec.static_loads.front().s;
  for (size_t k = 0; k < s_left.size(); ++k) {
    if (std::abs(s_left[k] - s_load) > 1e-9) continue;
    const int node = model->rail_nodes(track::RailSide::kLeft)[k].value;
    std::cout << fmt::format(
        "[ ccx agreement ] {:<24} left rail at s = {} m: Ferro (ux, uy, uz) = ({:.6e}, {:.6e}, "
        "{:.6e}) m, ccx ({:.6e}, {:.6e}, {:.6e}) m\n",
        name, s_load, sol.u[6 * node], sol.u[6 * node + 1], sol.u[6 * node + 2], u[6 * node], u[6 * node + 1],
        u[6 * node + 2]);
  }
  ::testing::Test::RecordProperty("max_rel_uz", fmt::format("{:.3e}", a.max_rel_uz));
  ::testing::Test::RecordProperty("max_abs_translation_m", fmt::format("{:.3e}", a.max_abs_translation));
  ::testing::Test::RecordProperty("ccx_seconds", fmt::format("{:.2f}", a.seconds_first + a.seconds_second));
  return a;
}

struct Variant {
  std::string name;
  std::function<void(track::TrackSpec*)> modify;
};

void LoadAt(double s, track::TrackSpec* spec) {
  for (auto& load : spec->static_loads) load.s = s;
}
void IntermediateSleeperNodes(track::TrackSpec* spec) {
  auto& g = spec->sleeper_geometries["A"];
  g.start_intermediate_nodes = 1;
  g.middle_intermediate_nodes = 4;
  g.end_intermediate_nodes = 1;
}
void Inclination(track::TrackSpec* spec) { spec->rail_types["UIC60"].inclination = 1.0 / 20.0; }
void CentroidHeight(track::TrackSpec* spec) { spec->rail_types["UIC60"].centroid_height_above_pad = 0.08; }

// Sleepers of the 60 m track lie at 0.3 + 0.6·i m: 30.3 m is over a sleeper, 30.0 m mid-span.
const Variant kVariants[] = {
    {"LoadOverSleeper", [](track::TrackSpec*) {}},
    {"LoadAtMidSpan", [](track::TrackSpec* s) { LoadAt(30.0, s); }},
    {"SleeperIntermediateNodes", IntermediateSleeperNodes},
    {"GravityOn", [](track::TrackSpec* s) { s->static_analysis.include_gravity = true; }},
    {"RailInclination1in20", Inclination},
    {"CentroidHeight0p08", CentroidHeight},
    {"AllVariantsTogether",
     [](track::TrackSpec* s) {
       LoadAt(30.0, s);
       IntermediateSleeperNodes(s);
       s->static_analysis.include_gravity = true;
       Inclination(s);
       CentroidHeight(s);
     }},
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

class CalculixTrackTest : public ::testing::TestWithParam<Variant> {};

TEST_P(CalculixTrackTest, FerroAndCalculixAgreeAtEveryNodeToRoundOff) {
  FERRO_REQUIRE_CALCULIX();
  track::TrackSpec spec = track::testing::MakePaperValidationSpec(60.0, 30.3);
  spec.static_analysis.include_gravity = false;
  GetParam().modify(&spec);
  const Agreement a = SolveBothAndCompare(spec, GetParam().name);
  ASSERT_GT(a.n_nodes, 0);
  EXPECT_LE(a.max_rel_uz, kTrackTol * TolScale());
  EXPECT_LE(a.max_rel_translation, kTrackTol * TolScale());
  EXPECT_LE(a.max_rel_rotation, kTrackTol * TolScale());
}

INSTANTIATE_TEST_SUITE_P(PaperValidationTrack60m, CalculixTrackTest, ::testing::ValuesIn(kVariants),
                         [](const ::testing::TestParamInfo<Variant>& p) { return p.param.name; });

// The full 500 m track of the paper, loads over the sleeper at 250 m (sleepers at 0.4 + 0.6·i).
// About 10 s of ccx time (two load cases, each run twice for the refined readback);
// FERRO_CALCULIX_FULL=0 skips it (tests/data/calculix/run_full_500m.sh runs it alone).
TEST(CalculixTrackFull, PaperValidationTrack500mAgreesToRoundOff) {
  const char* full = std::getenv("FERRO_CALCULIX_FULL");
  if (full != nullptr && std::string(full) == "0") GTEST_SKIP() << "FERRO_CALCULIX_FULL=0 skips the 500 m case";
  FERRO_REQUIRE_CALCULIX();
  for (bool gravity : {false, true}) {
    track::TrackSpec spec = track::testing::MakePaperValidationSpec(500.0, 250.0);
    spec.static_analysis.include_gravity = gravity;
    const Agreement a = SolveBothAndCompare(spec, gravity ? "Full500mGravityOn" : "Full500m");
    ASSERT_GT(a.n_nodes, 0);
    EXPECT_LE(a.max_rel_uz, kTrackTol * TolScale());
    EXPECT_LE(a.max_rel_translation, kTrackTol * TolScale());
    EXPECT_LE(a.max_rel_rotation, kTrackTol * TolScale());
  }
}

}  // namespace
}  // namespace ferro::calculix
