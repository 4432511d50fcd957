#pragma once
/// @file The EN 14363 / EN 12299 assessment of a run on disk (docs/assessment.md §7, docs/cosim.md
/// §4): the floor accelerations in `ferro comfort`'s input format, the 2 m sliding means, the
/// band-passed accelerations, comfort.json and comfort_cc.csv per floor point, and the summary
/// sections `en14363` and `en12299`. Units SI; files written at the end of the run.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cosim/run_assessment.h"

namespace ferro::results {

/// Names of the run's wheelsets, wheels ("<wheelset>.<left|right>") and bogie frames.
struct AssessmentNames {
  std::vector<std::string> wheelsets{};
  std::vector<std::string> wheels{};
  std::vector<std::string> bogie_frames{};
};

/// Writes, in `dir`:
/// - floor_front.csv, floor_centre.csv, floor_rear.csv (with a car body): `t_s,ax_m_s2,ay_m_s2,az_m_s2`,
///   the specific force at the floor point in V, the whole run (`ferro comfort` reads them);
/// - bogie_frames.csv (with bogie frames): `t_s,<frame>.ay_m_s2,<frame>.az_m_s2`, in G;
/// - en14363_2m.csv: `distance_m,t_s`, per wheel `<wheel>.Y_Q_2m`, per axle `<wheelset>.sumY_2m_N`;
/// - en14363_accelerations.csv: `t_s,ay_front,ay_rear,az_front,az_rear` (m/s², 0.4–10 Hz band);
/// - comfort/<point>/comfort.json and comfort_cc.csv (assessment/comfort_report.h).
/// Returns the summary sections {"en14363": …, "en12299": …}.
/// @throws ferro::Error if a file cannot be written.
nlohmann::json WriteRunAssessment(const std::string& dir, const AssessmentNames& names,
                                  const cosim::RunHistory& history,
                                  const std::array<Vec3, cosim::kFloorPoints>& floor_points,
                                  const cosim::RunAssessmentInput& input, const cosim::RunAssessmentOptions& options,
                                  const cosim::RunAssessment& assessment);

}  // namespace ferro::results
