#pragma once
// One static track case solved twice, by Ferro (track::SolveStatic) and by CalculiX from the
// deck Ferro writes, for the CalculiX validation tests of straight and curved track. ccx gets the
// point loads as nodal loads and computes the self-weight itself (the deck's closed form, not
// Ferro's gravity_load()).

#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "calculix/calculix_deck.h"
#include "common/diagnostics.h"
#include "track/static_analysis.h"
#include "track/track_model.h"

namespace ferro::calculix::testing {

struct StaticPair {
  std::optional<track::TrackModel> model{};
  track::StaticSolution ferro{};
  VecX ccx{};  ///< ccx's nodal displacements, Ferro's DOF order
  CalculixRunReport report{};
};

/// Solves `spec` both ways, the deck under FERRO_BINARY_DIR/calculix/<folder>/<name>/. Records a
/// test failure and returns nullopt when the model cannot be built or ccx fails; expects Ferro's
/// relative residual below `residual_tol`.
inline std::optional<StaticPair> SolveWithFerroAndCalculix(const track::TrackSpec& spec, const std::string& folder,
                                                           const std::string& name, double residual_tol) {
  StaticPair p;
  Diagnostics diagnostics;
  p.model = track::TrackModel::Build(spec, &diagnostics);
  EXPECT_TRUE(p.model.has_value()) << diagnostics.Format();
  if (!p.model) return std::nullopt;
  p.ferro = track::SolveStatic(*p.model);
  EXPECT_LT(p.ferro.residual_norm, residual_tol);
  const bool gravity = spec.static_analysis.include_gravity;
  const VecX f_points = gravity ? VecX(p.ferro.f - p.model->gravity_load()) : p.ferro.f;
  const std::optional<Vec3> g = gravity ? std::optional<Vec3>(Vec3(0.0, 0.0, -spec.constants.gravity)) : std::nullopt;
  const std::filesystem::path dir = std::filesystem::path(FERRO_BINARY_DIR) / "calculix" / folder / name;
  std::filesystem::create_directories(dir);
  const std::string deck = (dir / (name + ".inp")).string();
  WriteCalculixDeck(p.model->mesh(), f_points, g, deck);
  std::string message;
  const bool ok = RunCalculix(deck, &p.ccx, &message, {}, &p.report);
  EXPECT_TRUE(ok) << message;
  if (!ok) return std::nullopt;
  return p;
}

}  // namespace ferro::calculix::testing
