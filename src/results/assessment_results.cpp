#include "results/assessment_results.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "assessment/comfort_report.h"
#include "common/error.h"

namespace ferro::results {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/* A number, or null when it is not finite (an infinite "no limit", an undefined value). */
json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/* Writes a CSV of `header` and the rows that `row(k, file)` prints, k < rows. */
template <typename RowFn>
void WriteCsv(const std::string& path, const std::string& header, Eigen::Index rows, RowFn row) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  FERRO_THROW_UNLESS(f != nullptr, fmt::format("cannot write '{}'", path));
  std::fprintf(f, "%s\n", header.c_str());
  for (Eigen::Index k = 0; k < rows; ++k) {
    row(k, f);
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  const bool closed = std::fclose(f) == 0;
  FERRO_THROW_UNLESS(ok && closed, fmt::format("cannot write '{}'", path));
}

json Statistics(const assessment::SectionStatistics& s) {
  return {{"p0_15", s.p_low}, {"p50", s.median}, {"p99_85", s.p_high}, {"max_abs", s.max_abs}};
}

json Acceleration(const assessment::AccelerationAssessment& a) {
  const bool limited = std::isfinite(a.max_limit_m_s2);
  return {{"p0_15_m_s2", a.band.p_low},
          {"p99_85_m_s2", a.band.p_high},
          {"max_abs_m_s2", a.band.max_abs},
          {"rms_m_s2", a.rms_m_s2},
          {"max_limit_m_s2", Num(a.max_limit_m_s2)},
          {"rms_limit_m_s2", Num(a.rms_limit_m_s2)},
          {"max_pass", limited ? json(a.max_pass) : json(nullptr)},
          {"rms_pass", limited ? json(a.rms_pass) : json(nullptr)}};
}

json Checked(double value, double limit, bool pass) {
  return {{"value", value}, {"limit", Num(limit)}, {"pass", pass}};
}

json Stability(const assessment::StabilityAssessment& a, const char* unit) {
  if (!a.evaluated) return nullptr;
  return {{"f0_hz", a.f0_hz},
          {fmt::format("max_rms_{}", unit), a.max_rms},
          {"at_distance_m", a.at_m},
          {fmt::format("limit_{}", unit), a.limit},
          {"pass", a.pass}};
}

json PerAxis(const Vec3& v) { return {{"x", Num(v.x())}, {"y", Num(v.y())}, {"z", Num(v.z())}}; }

}  // namespace

json WriteRunAssessment(const std::string& dir, const AssessmentNames& names, const cosim::RunHistory& h,
                        const std::array<Vec3, cosim::kFloorPoints>& floor_points,
                        const cosim::RunAssessmentInput& input, const cosim::RunAssessmentOptions& options,
                        const cosim::RunAssessment& r) {
  // 1. The recorded accelerations, whole run.
  if (h.has_carbody) {
    for (int i = 0; i < cosim::kFloorPoints; ++i) {
      WriteCsv(fmt::format("{}/floor_{}.csv", dir, cosim::kFloorPointNames[i]), "t_s,ax_m_s2,ay_m_s2,az_m_s2", h.size,
               [&](Eigen::Index k, std::FILE* f) {
                 std::fprintf(f, "%.6f,%.9e,%.9e,%.9e", h.t_s[k], h.floor_m_s2(k, 3 * i), h.floor_m_s2(k, 3 * i + 1),
                              h.floor_m_s2(k, 3 * i + 2));
               });
    }
  }
  if (!names.bogie_frames.empty()) {
    std::string header = "t_s";
    for (const std::string& b : names.bogie_frames) header += fmt::format(",{0}.ay_m_s2,{0}.az_m_s2", b);
    WriteCsv(dir + "/bogie_frames.csv", header, h.size, [&](Eigen::Index k, std::FILE* f) {
      std::fprintf(f, "%.6f", h.t_s[k]);
      for (Eigen::Index j = 0; j < h.bogie_m_s2.cols(); ++j) std::fprintf(f, ",%.9e", h.bogie_m_s2(k, j));
    });
  }
  // 2. The EN 14363 histories.
  {
    std::string header = "distance_m,t_s";
    for (const std::string& w : names.wheels) header += fmt::format(",{}.Y_Q_2m", w);
    for (const std::string& a : names.wheelsets) header += fmt::format(",{}.sumY_2m_N", a);
    WriteCsv(dir + "/en14363_2m.csv", header, r.window_distance_m.size(), [&](Eigen::Index k, std::FILE* f) {
      std::fprintf(f, "%.3f,%.6f", r.window_distance_m[k], r.window_t_s[k]);
      for (Eigen::Index j = 0; j < r.y_over_q_2m.cols(); ++j) std::fprintf(f, ",%.6e", r.y_over_q_2m(k, j));
      for (Eigen::Index j = 0; j < r.sum_y_2m_n.cols(); ++j) std::fprintf(f, ",%.6e", r.sum_y_2m_n(k, j));
    });
  }
  if (r.carbody_band_m_s2.rows() > 0) {
    WriteCsv(dir + "/en14363_accelerations.csv", "t_s,ay_front_m_s2,ay_rear_m_s2,az_front_m_s2,az_rear_m_s2",
             r.carbody_band_m_s2.rows(), [&](Eigen::Index k, std::FILE* f) {
               std::fprintf(f, "%.6f,%.6e,%.6e,%.6e,%.6e", r.accel_t_s[k], r.carbody_band_m_s2(k, 0),
                            r.carbody_band_m_s2(k, 1), r.carbody_band_m_s2(k, 2), r.carbody_band_m_s2(k, 3));
             });
  }

  // 3. summary.json: en14363.
  json en;
  en["standard"] =
      "EN 14363:2005 normal method as transcribed (docs/assessment.md §5): Y, Q low-pass 20 Hz (Butterworth 4), 2 m "
      "sliding mean every 0.5 m, P0.15/P50/P99.85; accelerations band-pass 0.4-10 Hz";
  en["evaluated"] = r.evaluated;
  en["section"] = {{"t_start_s", r.section_t_start_s},
                   {"t_end_s", r.section_t_end_s},
                   {"length_m", r.section_length_m},
                   {"curve_radius_m", Num(r.curve_radius_m)}};
  json wheels = json::object();
  std::vector<std::string> chattering;
  for (size_t w = 0; w < r.wheels.size(); ++w) {
    const cosim::WheelRunAssessment& wr = r.wheels[w];
    json y_q = Statistics(wr.forces.y_over_q_2m);
    y_q["limit"] = wr.forces.y_over_q_limit ? json(*wr.forces.y_over_q_limit) : json(nullptr);
    y_q["pass"] = wr.forces.y_over_q_pass;
    wheels[names.wheels[w]] = {
        {"static_load_Q0_N", input.static_wheel_loads[w]},
        {"Y_over_Q_2m", y_q},
        {"Y_qst_N", Checked(wr.forces.y_qst_n, wr.limits.y_qst_n, wr.y_qst_pass)},
        {"Q_qst_N", Checked(wr.forces.q_qst_n, wr.limits.q_qst_n, wr.q_qst_pass)},
        {"Q_max_N", Checked(wr.forces.q_max_n, wr.limits.q_max_n, wr.q_max_pass)},
        {"unloading_dQ_over_Q", Checked(wr.max_unloading, options.unloading_limit, wr.unloading_pass)},
        {"Q_rate_rms_Q0_per_s", wr.q_rate_rms / input.static_wheel_loads[w]},
        {"contact_chatter", wr.chatter}};
    if (wr.chatter) chattering.push_back(names.wheels[w]);
  }
  en["wheels"] = wheels;
  json axles = json::object();
  for (size_t k = 0; k < r.axles.size(); ++k) {
    json sy = Statistics(r.axles[k].sum_y_2m);
    sy["limit"] = r.axles[k].sum_y_limit_n;
    sy["pass"] = r.axles[k].sum_y_pass;
    axles[names.wheelsets[k]] = {
        {"static_axle_load_P_N", input.static_wheel_loads[2 * k] + input.static_wheel_loads[2 * k + 1]},
        {"sum_Y_2m_N", sy}};
  }
  en["axles"] = axles;
  json carbody = json::object();
  const char* over[2] = {"front", "rear"};
  for (size_t p = 0; p < r.carbody.size(); ++p)
    carbody[over[p]] = {{"lateral_y_star", Acceleration(r.carbody[p][0])},
                        {"vertical_z_star", Acceleration(r.carbody[p][1])}};
  en["carbody"] = carbody;
  json bogies = json::object();
  for (size_t b = 0; b < r.bogies.size(); ++b)
    bogies[names.bogie_frames[b]] = {{"mass_kg", input.bogie_masses[b]},
                                     {"lateral_y_plus", Acceleration(r.bogies[b][0])},
                                     {"vertical_z_plus", Acceleration(r.bogies[b][1])}};
  en["bogie_frames"] = bogies;
  // The instability criterion per axle (docs/assessment.md §5.4).
  json stability = json::object();
  for (size_t k = 0; k < r.axle_stability.size(); ++k)
    stability[names.wheelsets[k]] = {{"sum_Y_rms", Stability(r.axle_stability[k], "N")},
                                     {"bogie_frame_y_plus_rms", Stability(r.bogie_stability[k], "m_s2")}};
  en["stability"] = {
      {"axles", stability},
      {"what",
       "sliding r.m.s. over 100 m every 10 m of the signal band-passed f0 +/- 2 Hz, f0 in 3-15 Hz the band "
       "with the largest value; sum_Y_rms against (sum Y)_2m limit / 2 (normal method), the bogie frame's "
       "lateral acceleration over the axle against (12 - m+/5)/2 m/s^2 (simplified method); at_distance_m: "
       "the window centre, distance travelled since t = 0 (docs/assessment.md section 5.4)"}};
  en["limits"] = {
      {"Y_over_Q_2m", "0.8 for R >= 250 m (none below: small-radius criterion not implemented)"},
      {"sum_Y_2m_N", fmt::format("{} (10e3 + P/3), P the static axle load in N", options.track_shift_alpha)},
      {"Q_max_N", "min(90e3 + Q0, 200e3/190e3/180e3/170e3/160e3 for V <= 160/200/250/300/> 300 km/h) UNVERIFIED"},
      {"Y_qst_N", "60e3 UNVERIFIED"},
      {"Q_qst_N", "145e3 UNVERIFIED"},
      {"unloading_dQ_over_Q", "0.6 (the twist-test limit, as an indicator)"},
      {"carbody_m_s2", fmt::format("max |P0.15|,|P99.85| lateral {} vertical {}; r.m.s. lateral {} vertical {} "
                                   "(passenger coaches) UNVERIFIED",
                                   options.ride_limits.lateral_max, options.ride_limits.vertical_max,
                                   options.ride_limits.lateral_rms, options.ride_limits.vertical_rms)},
      {"bogie_frames", "0.4-10 Hz values reported without a limit"},
      {"stability_sum_Y_rms_N", fmt::format("{} (10e3 + P/3) / 2 UNVERIFIED", options.track_shift_alpha)},
      {"stability_y_plus_rms_m_s2", "(12 - m+/5) / 2, m+ the bogie mass in t UNVERIFIED"}};
  en["all_pass"] = r.evaluated ? json(r.all_pass) : json(nullptr);
  // Contact chatter (docs/assessment.md §7.2): the wheels, and a note that says what it means.
  en["contact_chatter"] = {
      {"wheels", chattering},
      {"threshold_Q0_per_s", cosim::kChatterRate},
      {"what",
       "the largest r.m.s., over the section's 0.5 s windows, of the unfiltered wheel load's rate of "
       "change, in Q0/s (docs/assessment.md section 7.2)"}};
  std::vector<std::string> notes = r.notes;
  if (!chattering.empty()) {
    std::string list;
    for (const std::string& name : chattering) list += (list.empty() ? "" : ", ") + name;
    notes.push_back(fmt::format(
        "the contact of {} chatters: its unfiltered wheel load changes faster than {} Q0/s r.m.s. over 0.5 s (a "
        "sustained oscillation of amplitude Q0 at 56 Hz); the unfiltered maxima of Q, Y/Q and sum Y are not physical "
        "there, "
        "the 20 Hz and 2 m values much less affected (docs/validation.md, Realistic track)",
        list, cosim::kChatterRate));
  }
  en["notes"] = notes;

  // 4. summary.json: en12299, and the per-point files of `ferro comfort`.
  json ride;
  if (!r.comfort.empty()) {
    ride["standard"] = "EN 12299:2009 mean comfort, standard method (N_MV); continuous comfort Cc; Sperling Wz";
    ride["duration_s"] = r.comfort_duration_s;
    ride["short_record"] = r.comfort_short;
    ride["note"] = r.comfort_short ? "the section is shorter than the 5 min N_MV needs: N_MV is from a partial "
                                     "period (an indication, not an EN 12299 value)"
                                   : "";
    json points = json::object();
    double worst = -1.0;
    std::string worst_point;
    for (int i = 0; i < cosim::kFloorPoints; ++i) {
      const assessment::RideComfortResult& c = r.comfort[static_cast<size_t>(i)];
      const std::string point_dir = fmt::format("{}/comfort/{}", dir, cosim::kFloorPointNames[i]);
      fs::create_directories(point_dir);
      assessment::ComfortRecordInfo info;
      info.file = fmt::format("floor_{}.csv (t >= {} s)", cosim::kFloorPointNames[i], r.section_t_start_s);
      info.samples = r.accel_t_s.size();
      info.t0_s = r.section_t_start_s;
      info.duration_s = r.comfort_duration_s;
      assessment::WriteComfortJson(point_dir + "/comfort.json", info, options.comfort, c);
      assessment::WriteContinuousComfortCsv(point_dir + "/comfort_cc.csv", c);
      Vec3 max_cc = Vec3::Zero();
      for (int a = 0; a < 3; ++a) max_cc[a] = c.cc_m_s2.rows() > 0 ? c.cc_m_s2.col(a).maxCoeff() : std::nan("");
      const Vec3& p = floor_points[static_cast<size_t>(i)];
      points[cosim::kFloorPointNames[i]] = {
          {"position_V_m", {p.x(), p.y(), p.z()}},
          {"n_mv", c.n_mv},
          {"n_mv_scale", std::string(assessment::ComfortScale(c.n_mv))},
          {"partial_period", c.partial},
          {"num_blocks", c.num_blocks},
          {"p95_m_s2", PerAxis(c.periods.at(static_cast<size_t>(c.n_mv_period)).a_p95_m_s2)},
          {"weighted_rms_m_s2", PerAxis(c.weighted_rms_m_s2)},
          {"max_cc_m_s2", PerAxis(max_cc)},
          {"wz", PerAxis(c.wz)}};
      if (c.n_mv > worst) {
        worst = c.n_mv;
        worst_point = cosim::kFloorPointNames[i];
      }
    }
    ride["points"] = points;
    ride["max_n_mv"] = worst;
    ride["max_n_mv_point"] = worst_point;
  } else {
    ride["note"] = r.notes.empty() ? "no car body: not evaluated" : r.notes.back();
  }
  // 5. summary.json: curving, the quasi-static values on the constant part of the curve.
  const cosim::CurvingAssessment& c = r.curving;
  json curving = {{"evaluated", c.evaluated}, {"note", c.note}};
  if (c.evaluated) {
    curving["what"] =
        "medians (P50) over the frames with every wheelset on the arc, after skip_time: wheelset lateral shift y "
        "and angle of attack (yaw in T); per wheel the 20 Hz Y and Q (on the rail, T: Y + left, Q + down) and the "
        "largest contact's angle, with the share of frames at or above 45 deg (flange contact); per axle the 20 Hz "
        "sum Y; the force balance of steady curving M (V^2 kappa - g) beside the sums (docs/assessment.md section 7.1)";
    curving["radius_m"] = c.radius_m;
    curving["cant_angle_rad"] = c.cant_angle_rad;
    curving["arc_s_m"] = {c.arc_s_begin_m, c.arc_s_end_m};
    curving["section"] = {
        {"t_start_s", c.t_start_s}, {"t_end_s", c.t_end_s}, {"length_m", c.length_m}, {"speed_m_s", c.speed_m_s}};
    json curving_wheelsets = json::object();
    for (size_t k = 0; k < c.lateral_m.size(); ++k)
      curving_wheelsets[names.wheelsets[k]] = {{"lateral_shift_m", c.lateral_m[k]},
                                               {"angle_of_attack_rad", c.yaw_rad[k]},
                                               {"sum_Y_qst_N", c.sum_y_qst_n[k]}};
    curving["wheelsets"] = curving_wheelsets;
    json curving_wheels = json::object();
    for (size_t w = 0; w < c.y_qst_n.size(); ++w)
      curving_wheels[names.wheels[w]] = {{"Y_qst_N", c.y_qst_n[w]},
                                         {"Q_qst_N", c.q_qst_n[w]},
                                         {"contact_angle_rad", c.contact_angle_rad[w]},
                                         {"flange_contact_share", c.flange_share[w]}};
    curving["wheels"] = curving_wheels;
    curving["balance"] = {{"sum_Y_qst_N", c.sum_y_n},
                          {"expected_sum_Y_N", c.balance_sum_y_n},
                          {"sum_Q_qst_N", c.sum_q_n},
                          {"expected_sum_Q_N", c.balance_sum_q_n},
                          {"vehicle_mass_kg", input.vehicle_mass_kg}};
  }
  return {{"en14363", en}, {"en12299", ride}, {"curving", curving}};
}

}  // namespace ferro::results
