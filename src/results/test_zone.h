#pragma once
/// @file The simplified statistical evaluation of an EN 14363 test zone (`ferro test-zone`,
/// `ferro.test_zone`; docs/assessment.md §5.5): several runs (the zone's sections — the same
/// vehicle and speed on track sections of one kind, e.g. realisations of one irregularity
/// spectrum) read from their summary.json, and per assessment quantity the estimate
/// x̂ = x̄ + k s of assessment::EstimateTestZone against the quantity's limit.
///
/// Section value of each quantity (summary.json `en14363`):
/// | quantity | section value | k | limit |
/// |---|---|---|---|
/// | Y_over_Q_2m | max over the wheels of (Y/Q)_2m max_abs | 3 | smallest wheel limit (none below R 250 m) |
/// | sum_Y_2m_N | max over the axles of (ΣY)_2m max_abs | 3 | smallest axle limit |
/// | Q_max_N | max over the wheels of the P99.85 Q | 3 | smallest wheel limit |
/// | carbody_y_star_max_m_s2, carbody_z_star_max_m_s2 | max over the points over the bogies of max_abs | 2.2 | their limit |
/// | carbody_y_star_rms_m_s2, carbody_z_star_rms_m_s2 | max over those points of the r.m.s. | 2.2 | their limit |
/// The limit of a quantity is the smallest over the sections (the strictest). The instability
/// criterion and the quasi-static values are judged per section, not here.

#include <string>
#include <vector>

#include "assessment/en14363.h"

namespace ferro::results {

/// One quantity over the zone.
struct TestZoneQuantity {
  std::string name{};
  std::vector<double> values{};  ///< (n_sections) section values
  assessment::TestZoneEstimate estimate{};
  double limit{0.0};  ///< NaN: no limit
  bool has_limit{false};
  bool pass{true};  ///< estimate ≤ limit (true without a limit)
};

struct TestZone {
  std::vector<std::string> sections{};  ///< the summary.json files read, in order
  std::vector<TestZoneQuantity> quantities{};
  bool all_pass{true};
};

/// The summary.json of each input: a file itself, or DIR/<track>/summary.json of a run folder
/// (`track` "rigid" or "flexible"; empty: the only one there is).
/// @throws ferro::InputError naming the input when it is missing, ambiguous, not valid JSON (with
///         line and column), has no evaluated EN 14363 section, or when fewer than 2 are given.
TestZone AssessTestZone(const std::vector<std::string>& inputs, const std::string& track);

/// Writes DIR/test_zone.json and DIR/test_zone.csv (one row per section).
/// @throws ferro::Error if they cannot be written.
void WriteTestZone(const TestZone& zone, const std::string& dir);

}  // namespace ferro::results
