#include "results/run_report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "results/json_file.h"

namespace ferro::results {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kTracks[] = {"flexible", "rigid"};

/* The page's style: tables readable on screen and printed; pass green, fail red. */
constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1400px; color: #222; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #999; margin-top: 2em; } h3 { margin-top: 1.4em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 3px 8px; text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
td.pass { background: #d8f0d8; } td.fail { background: #f6c8c8; font-weight: bold; } td.na { color: #888; }
.notes li { color: #8a5a00; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #ccc; }
figcaption { font-size: 0.8em; color: #555; }
pre { background: #f6f6f6; padding: 1em; overflow-x: auto; font-size: 0.8em; }
)";

std::string ReadFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/* A number with 4 significant digits, scaled; "—" for null or a non-number. */
std::string Number(const json& v, double scale = 1.0, const char* format = "{:.4g}") {
  if (!v.is_number()) return "—";
  return fmt::format(fmt::runtime(format), scale * v.get<double>());
}

std::string Cell(const std::string& text) { return "<td>" + EscapeHtml(text) + "</td>"; }

/* A pass/fail cell: class pass or fail, n/a for null. Counts the failures. */
std::string PassCell(const json& v, int* failures) {
  if (!v.is_boolean()) return R"(<td class="na">n/a</td>)";
  if (v.get<bool>()) return R"(<td class="pass">pass</td>)";
  ++*failures;
  return R"(<td class="fail">FAIL</td>)";
}

std::string Header(std::initializer_list<const char*> names) {
  std::string h = "<tr>";
  for (const char* n : names) h += fmt::format("<th>{}</th>", n);
  return h + "</tr>\n";
}

std::string RunTable(const std::string& track, const json& s) {
  std::string h = fmt::format("<table id=\"run-{}\">\n", track) + Header({"quantity", "value"});
  const auto row = [&](const char* name, const std::string& value) {
    h += "<tr>" + Cell(name) + Cell(value) + "</tr>\n";
  };
  row("completed",
      MemberOrNull(s, "completed").is_boolean() && MemberOrNull(s, "completed").get<bool>() ? "yes" : "NO");
  if (MemberOrNull(s, "failure").is_string()) row("failure", MemberOrNull(s, "failure").get<std::string>());
  row("speed (km/h)", Number(MemberOrNull(s, "speed_kmh")));
  row("end time (s)", Number(MemberOrNull(s, "t_end")));
  row("transient omitted, skip_time (s)", Number(MemberOrNull(s, "skip_time")));
  row("exchange steps", Number(MemberOrNull(s, "exchange_steps"), 1.0, "{:.0f}"));
  row("track iterations per step", Number(MemberOrNull(s, "track_iterations_per_step"), 1.0, "{:.2f}"));
  row("wall time (s)", Number(MemberOrNull(s, "wall_seconds"), 1.0, "{:.1f}"));
  row("real-time factor", Number(MemberOrNull(s, "real_time_factor"), 1.0, "{:.2f}"));
  row("raw max Y/Q (unfiltered samples)", Number(MemberOrNull(s, "max_Y_over_Q")));
  row("raw max |ΣY| (kN, unfiltered)", Number(MemberOrNull(s, "max_abs_track_shift_force_N"), 1e-3));
  row("raw max unloading ΔQ/Q", Number(MemberOrNull(s, "max_wheel_unloading_dQ_over_Q")));
  return h + "</table>\n";
}

/* Track loading per wheel (summary.json track_loading): deflection, seat and foundation loads, dynamic factor. */
std::string TrackLoadingTable(const std::string& track, const json& t) {
  if (!t.is_object()) return "<p>Not in this summary (written by an older ferro).</p>\n";
  std::string h =
      fmt::format("<table id=\"track-loading-{}\">\n", track) +
      Header({"wheel", "rail deflection max (mm)", "rail-seat load max (kN)", "|lateral pad force| max (kN)",
              "sleeper foundation max (kN)", "dynamic factor Q<sub>max</sub>/Q0"});
  for (const auto& [name, w] : MemberOrNull(t, "wheels").items())
    h += "<tr>" + Cell(name) + Cell(Number(MemberOrNull(w, "max_rail_deflection_m"), 1e3, "{:.3f}")) +
         Cell(Number(MemberOrNull(w, "max_pad_vertical_N"), 1e-3, "{:.2f}")) +
         Cell(Number(MemberOrNull(w, "max_abs_pad_lateral_N"), 1e-3, "{:.2f}")) +
         Cell(Number(MemberOrNull(w, "max_sleeper_foundation_N"), 1e-3, "{:.2f}")) +
         Cell(Number(MemberOrNull(w, "dynamic_factor_Qmax_over_Q0"), 1.0, "{:.3f}")) + "</tr>\n";
  h += "</table>\n";
  if (MemberOrNull(t, "what").is_string())
    h += "<p>" + EscapeHtml(MemberOrNull(t, "what").get<std::string>()) + "</p>\n";
  return h;
}

std::string HuntingTable(const std::string& track, const json& s) {
  std::string h = fmt::format("<table id=\"hunting-{}\">\n", track) +
                  Header({"wheelset", "verdict", "basis", "σ (1/s)", "f (Hz)", "λ (m)", "amplitude start (mm)",
                          "amplitude end (mm)"});
  for (const auto& [name, m] : MemberOrNull(s, "wheelsets").items()) {
    h +=
        "<tr>" + Cell(name) +
        Cell(MemberOrNull(m, "verdict").is_string() ? MemberOrNull(m, "verdict").get<std::string>() : "—") +
        Cell(MemberOrNull(m, "verdict_basis").is_string() ? MemberOrNull(m, "verdict_basis").get<std::string>() : "—") +
        Cell(Number(MemberOrNull(m, "verdict_decay_rate_per_s"), 1.0, "{:+.3f}")) +
        Cell(Number(MemberOrNull(m, "frequency_hz"), 1.0, "{:.2f}")) +
        Cell(Number(MemberOrNull(m, "wavelength_m"), 1.0, "{:.1f}")) +
        Cell(Number(MemberOrNull(m, "amplitude_start_m"), 1e3, "{:.3f}")) +
        Cell(Number(MemberOrNull(m, "amplitude_end_m"), 1e3, "{:.3f}")) + "</tr>\n";
  }
  return h + "</table>\n";
}

/* value, limit, pass of a {value, limit, pass} object, scaled. */
std::string Checked(const json& c, double scale, int* failures, const char* format = "{:.4g}") {
  return Cell(Number(MemberOrNull(c, "value"), scale, format)) + Cell(Number(MemberOrNull(c, "limit"), scale, format)) +
         PassCell(MemberOrNull(c, "pass"), failures);
}

std::string En14363Tables(const std::string& track, const json& en, int* failures) {
  std::string h;
  const json& section = MemberOrNull(en, "section");
  h += fmt::format("<p>Section assessed: t = {} … {} s, {} m; smallest curve radius under the vehicle: {}.</p>\n",
                   Number(MemberOrNull(section, "t_start_s")), Number(MemberOrNull(section, "t_end_s")),
                   Number(MemberOrNull(section, "length_m"), 1.0, "{:.1f}"),
                   MemberOrNull(section, "curve_radius_m").is_number()
                       ? Number(MemberOrNull(section, "curve_radius_m"), 1.0, "{:.0f} m")
                       : std::string("straight track"));
  h += "<h4>Running safety and track loading, per wheel</h4>\n";
  h += fmt::format("<table id=\"en14363-wheels-{}\">\n", track) +
       Header({"wheel", "(Y/Q)<sub>2m</sub> max", "limit", "", "Y<sub>qst</sub> (kN)", "limit", "",
               "Q<sub>qst</sub> (kN)", "limit", "", "Q<sub>max</sub> P99.85 (kN)", "limit", "", "ΔQ/Q unloading",
               "limit", ""});
  for (const auto& [name, w] : MemberOrNull(en, "wheels").items()) {
    const json& yq = MemberOrNull(w, "Y_over_Q_2m");
    h += "<tr>" + Cell(name) + Cell(Number(MemberOrNull(yq, "max_abs"), 1.0, "{:.3f}")) +
         Cell(Number(MemberOrNull(yq, "limit"), 1.0, "{:.2f}")) + PassCell(MemberOrNull(yq, "pass"), failures) +
         Checked(MemberOrNull(w, "Y_qst_N"), 1e-3, failures, "{:.2f}") +
         Checked(MemberOrNull(w, "Q_qst_N"), 1e-3, failures, "{:.2f}") +
         Checked(MemberOrNull(w, "Q_max_N"), 1e-3, failures, "{:.2f}") +
         Checked(MemberOrNull(w, "unloading_dQ_over_Q"), 1.0, failures, "{:.3f}") + "</tr>\n";
  }
  h += "</table>\n<h4>Track shift force, per axle</h4>\n";
  h += fmt::format("<table id=\"en14363-axles-{}\">\n", track) +
       Header({"axle", "P static (kN)", "(ΣY)<sub>2m</sub> max (kN)", "limit 10 kN + P/3 (kN)", ""});
  for (const auto& [name, a] : MemberOrNull(en, "axles").items()) {
    const json& sy = MemberOrNull(a, "sum_Y_2m_N");
    h += "<tr>" + Cell(name) + Cell(Number(MemberOrNull(a, "static_axle_load_P_N"), 1e-3, "{:.2f}")) +
         Cell(Number(MemberOrNull(sy, "max_abs"), 1e-3, "{:.3f}")) +
         Cell(Number(MemberOrNull(sy, "limit"), 1e-3, "{:.2f}")) + PassCell(MemberOrNull(sy, "pass"), failures) +
         "</tr>\n";
  }
  h += "</table>\n";
  if (MemberOrNull(en, "stability").is_object()) {
    // The instability criterion (docs/assessment.md §5.4).
    h += "<h4>Running stability (instability criterion: f0 ± 2 Hz band-pass, r.m.s. over 100 m every 10 m)</h4>\n";
    h += fmt::format("<table id=\"en14363-stability-{}\">\n", track) +
         Header({"axle", "(ΣY)<sub>rms</sub> max (kN)", "f0 (Hz)", "limit (kN)", "",
                 "ÿ+<sub>rms</sub> over the axle (m/s²)", "f0 (Hz)", "limit (m/s²)", ""});
    for (const auto& [name, a] : MemberOrNull(MemberOrNull(en, "stability"), "axles").items()) {
      const json& sy = MemberOrNull(a, "sum_Y_rms");
      const json& yp = MemberOrNull(a, "bogie_frame_y_plus_rms");
      h += "<tr>" + Cell(name) + Cell(Number(MemberOrNull(sy, "max_rms_N"), 1e-3, "{:.2f}")) +
           Cell(Number(MemberOrNull(sy, "f0_hz"), 1.0, "{:.2f}")) +
           Cell(Number(MemberOrNull(sy, "limit_N"), 1e-3, "{:.2f}")) + PassCell(MemberOrNull(sy, "pass"), failures) +
           Cell(Number(MemberOrNull(yp, "max_rms_m_s2"), 1.0, "{:.3f}")) +
           Cell(Number(MemberOrNull(yp, "f0_hz"), 1.0, "{:.2f}")) +
           Cell(Number(MemberOrNull(yp, "limit_m_s2"), 1.0, "{:.3f}")) + PassCell(MemberOrNull(yp, "pass"), failures) +
           "</tr>\n";
    }
    h += "</table>\n";
  }
  h += "<h4>Accelerations (0.4–10 Hz band-pass)</h4>\n";
  h += fmt::format("<table id=\"en14363-accelerations-{}\">\n", track) +
       Header({"where", "quantity", "max |P0.15|, |P99.85| (m/s²)", "limit", "", "r.m.s. (m/s²)", "limit", ""});
  const auto acc_row = [&](const std::string& where, const char* quantity, const json& a) {
    h += "<tr>" + Cell(where) + "<td>" + quantity + "</td>" +
         Cell(Number(MemberOrNull(a, "max_abs_m_s2"), 1.0, "{:.3f}")) +
         Cell(Number(MemberOrNull(a, "max_limit_m_s2"))) + PassCell(MemberOrNull(a, "max_pass"), failures) +
         Cell(Number(MemberOrNull(a, "rms_m_s2"), 1.0, "{:.3f}")) + Cell(Number(MemberOrNull(a, "rms_limit_m_s2"))) +
         PassCell(MemberOrNull(a, "rms_pass"), failures) + "</tr>\n";
  };
  for (const auto& [where, c] : MemberOrNull(en, "carbody").items()) {
    acc_row("car body over the " + where + " bogie", "ÿ* lateral", MemberOrNull(c, "lateral_y_star"));
    acc_row("car body over the " + where + " bogie", "z̈* vertical", MemberOrNull(c, "vertical_z_star"));
  }
  for (const auto& [name, b] : MemberOrNull(en, "bogie_frames").items()) {
    acc_row("bogie frame " + name, "ÿ+ lateral", MemberOrNull(b, "lateral_y_plus"));
    acc_row("bogie frame " + name, "z̈+ vertical", MemberOrNull(b, "vertical_z_plus"));
  }
  h += "</table>\n<p>Limits and their sources: ";
  for (const auto& [name, text] : MemberOrNull(en, "limits").items())
    h += fmt::format("<b>{}</b>: {}; ", EscapeHtml(name), EscapeHtml(text.is_string() ? text.get<std::string>() : ""));
  h += "(docs/assessment.md §5.3).</p>\n";
  return h;
}

/* The quasi-static curving table (summary.json curving): per wheelset and per wheel. */
std::string CurvingTables(const std::string& track, const json& c) {
  if (!c.is_object()) return "<p>Not in this summary (written by an older ferro).</p>\n";
  if (!MemberOrNull(c, "evaluated").is_boolean() || !MemberOrNull(c, "evaluated").get<bool>())
    return "<p>No curving table: " +
           EscapeHtml(MemberOrNull(c, "note").is_string() ? MemberOrNull(c, "note").get<std::string>() : "") + "</p>\n";
  const json& section = MemberOrNull(c, "section");
  const json& b = MemberOrNull(c, "balance");
  std::string h = fmt::format(
      "<p>The arc of R = {} m (cant angle {} mrad), s = {} … {} m; every wheelset on it for t = {} … {} s ({} m "
      "at {} km/h). Medians there.</p>\n",
      Number(MemberOrNull(c, "radius_m"), 1.0, "{:.0f}"), Number(MemberOrNull(c, "cant_angle_rad"), 1e3, "{:.1f}"),
      Number(MemberOrNull(c, "arc_s_m")[0], 1.0, "{:.0f}"), Number(MemberOrNull(c, "arc_s_m")[1], 1.0, "{:.0f}"),
      Number(MemberOrNull(section, "t_start_s"), 1.0, "{:.2f}"),
      Number(MemberOrNull(section, "t_end_s"), 1.0, "{:.2f}"), Number(MemberOrNull(section, "length_m"), 1.0, "{:.1f}"),
      Number(MemberOrNull(section, "speed_m_s"), 3.6, "{:.1f}"));
  h += fmt::format("<table id=\"curving-wheelsets-{}\">\n", track) +
       Header({"wheelset", "lateral shift y (mm)", "angle of attack (mrad)", "ΣY<sub>qst</sub> (kN)"});
  for (const auto& [name, w] : MemberOrNull(c, "wheelsets").items())
    h += "<tr>" + Cell(name) + Cell(Number(MemberOrNull(w, "lateral_shift_m"), 1e3, "{:.2f}")) +
         Cell(Number(MemberOrNull(w, "angle_of_attack_rad"), 1e3, "{:.2f}")) +
         Cell(Number(MemberOrNull(w, "sum_Y_qst_N"), 1e-3, "{:.2f}")) + "</tr>\n";
  h += "</table>\n";
  h += fmt::format("<table id=\"curving-wheels-{}\">\n", track) +
       Header({"wheel", "Y<sub>qst</sub> (kN)", "Q<sub>qst</sub> (kN)", "contact angle (°)",
               "flange contact (% of time)"});
  for (const auto& [name, w] : MemberOrNull(c, "wheels").items())
    h += "<tr>" + Cell(name) + Cell(Number(MemberOrNull(w, "Y_qst_N"), 1e-3, "{:.2f}")) +
         Cell(Number(MemberOrNull(w, "Q_qst_N"), 1e-3, "{:.2f}")) +
         Cell(Number(MemberOrNull(w, "contact_angle_rad"), 180.0 / 3.14159265358979323846, "{:.1f}")) +
         Cell(Number(MemberOrNull(w, "flange_contact_share"), 100.0, "{:.0f}")) + "</tr>\n";
  h += "</table>\n";
  h += fmt::format(
      "<p>Force balance of steady curving, M (V² κ − g) with M = {} kg: ΣY {} kN (balance {} kN), ΣQ {} kN "
      "(balance {} kN).</p>\n",
      Number(MemberOrNull(b, "vehicle_mass_kg"), 1.0, "{:.0f}"), Number(MemberOrNull(b, "sum_Y_qst_N"), 1e-3, "{:.2f}"),
      Number(MemberOrNull(b, "expected_sum_Y_N"), 1e-3, "{:.2f}"),
      Number(MemberOrNull(b, "sum_Q_qst_N"), 1e-3, "{:.1f}"),
      Number(MemberOrNull(b, "expected_sum_Q_N"), 1e-3, "{:.1f}"));
  return h;
}

std::string En12299Table(const std::string& track, const json& ride) {
  std::string h;
  if (!MemberOrNull(ride, "points").is_object()) {
    return fmt::format(
        "<p id=\"en12299-{}\">Not evaluated: {}</p>\n", track,
        EscapeHtml(MemberOrNull(ride, "note").is_string() ? MemberOrNull(ride, "note").get<std::string>() : ""));
  }
  if (MemberOrNull(ride, "short_record").is_boolean() && MemberOrNull(ride, "short_record").get<bool>())
    h += fmt::format("<p class=\"notes\"><b>Short record ({} s):</b> {}</p>\n",
                     Number(MemberOrNull(ride, "duration_s"), 1.0, "{:.1f}"),
                     EscapeHtml(MemberOrNull(ride, "note").get<std::string>()));
  h += fmt::format("<table id=\"en12299-{}\">\n", track) +
       Header({"floor point", "N<sub>MV</sub>", "scale", "partial period", "5 s blocks", "P95 x (m/s²)", "P95 y",
               "P95 z", "Wz x", "Wz y", "Wz z", "max Cc x (m/s²)", "max Cc y", "max Cc z"});
  for (const auto& [name, p] : MemberOrNull(ride, "points").items()) {
    h += "<tr>" + Cell(name) + Cell(Number(MemberOrNull(p, "n_mv"), 1.0, "{:.3f}")) +
         Cell(MemberOrNull(p, "n_mv_scale").is_string() ? MemberOrNull(p, "n_mv_scale").get<std::string>() : "—") +
         Cell(MemberOrNull(p, "partial_period").is_boolean() && MemberOrNull(p, "partial_period").get<bool>() ? "yes"
                                                                                                              : "no") +
         Cell(Number(MemberOrNull(p, "num_blocks"), 1.0, "{:.0f}"));
    for (const char* group : {"p95_m_s2", "wz", "max_cc_m_s2"})
      for (const char* axis : {"x", "y", "z"})
        h += Cell(Number(MemberOrNull(MemberOrNull(p, group), axis), 1.0, "{:.3f}"));
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

}  // namespace

std::string EscapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((bytes.size() + 2) / 3));
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  if (i < bytes.size()) {  // 1 or 2 bytes left: pad to 4 characters
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

RunReportInfo WriteRunReport(const std::string& dir) {
  const fs::path root(dir);
  // 1. The track folders with a summary (or DIR itself is one).
  std::vector<std::pair<std::string, fs::path>> tracks;
  for (const char* t : kTracks)
    if (fs::is_regular_file(root / t / "summary.json")) tracks.emplace_back(t, root / t);
  if (tracks.empty() && fs::is_regular_file(root / "summary.json")) tracks.emplace_back(root.filename().string(), root);
  if (tracks.empty())
    throw InputError(
        fmt::format("{}: error: report: no run output; expected flexible/summary.json and/or "
                    "rigid/summary.json (the folder of `ferro run --out`)\n",
                    dir));
  RunReportInfo info;
  info.path = (root / "report.html").string();
  std::string body;
  const fs::path echo_path = root / "resolved-run.yaml";
  const std::string echo = fs::is_regular_file(echo_path) ? ReadFile(echo_path) : std::string();
  std::string name = root.filename().string();
  for (std::istringstream lines(echo); std::getline(lines, name);)
    if (name.rfind("name: ", 0) == 0) break;
  if (name.rfind("name: ", 0) == 0) name = name.substr(6);

  // 2. Per track: outcome, hunting, EN 14363, EN 12299, notes.
  for (const auto& [track, folder] : tracks) {
    const fs::path summary_path = folder / "summary.json";
    const json s = ReadJsonFile(summary_path.string(), "summary");
    ++info.tracks;
    body += fmt::format("<h2 id=\"track-{0}\">{0} track</h2>\n<h3>Run</h3>\n", EscapeHtml(track));
    body += RunTable(track, s);
    body += "<h3>Hunting (lateral motion of the wheelsets after skip_time)</h3>\n" + HuntingTable(track, s);
    const json& en = MemberOrNull(s, "en14363");
    body += "<h3>EN 14363: running safety, track loading, ride</h3>\n";
    if (en.is_object()) {
      body += En14363Tables(track, en, &info.failed_checks);
      body += fmt::format("<p>All EN 14363 checks with a limit: {}</p>\n",
                          MemberOrNull(en, "all_pass").is_boolean()
                              ? (MemberOrNull(en, "all_pass").get<bool>() ? "pass" : "FAIL")
                              : "not evaluated");
    } else {
      body += "<p>Not in this summary (written by an older ferro).</p>\n";
    }
    body += "<h3>Curving: quasi-static values on the arc</h3>\n" + CurvingTables(track, MemberOrNull(s, "curving"));
    body += "<h3>Track loading under the wheels</h3>\n" + TrackLoadingTable(track, MemberOrNull(s, "track_loading"));
    body += "<h3>EN 12299: ride comfort on the floor</h3>\n" + En12299Table(track, MemberOrNull(s, "en12299"));
    if (MemberOrNull(en, "notes").is_array() && !MemberOrNull(en, "notes").empty()) {
      body += "<h3>Notes</h3>\n<ul class=\"notes\">\n";
      for (const json& n : MemberOrNull(en, "notes")) body += "<li>" + EscapeHtml(n.get<std::string>()) + "</li>\n";
      body += "</ul>\n";
    }
  }

  // 3. The plots, embedded.
  std::vector<fs::path> pngs;
  if (fs::is_directory(root))
    for (const auto& e : fs::directory_iterator(root))
      if (e.is_regular_file() && e.path().extension() == ".png") pngs.push_back(e.path());
  std::sort(pngs.begin(), pngs.end());
  body += "<h2>Plots</h2>\n<div id=\"plots\">\n";
  if (pngs.empty()) body += "<p>No plots in this folder (run `ferro report` without --no-plots).</p>\n";
  for (const fs::path& p : pngs) {
    body += fmt::format(
        "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}</figcaption></figure>\n",
        EscapeHtml(p.filename().string()), Base64(ReadFile(p)));
    ++info.images;
  }
  body += "</div>\n";

  // 4. The model echo.
  body += "<h2>Resolved run file (the model echo)</h2>\n<pre id=\"model-echo\">" +
          EscapeHtml(echo.empty() ? "(no resolved-run.yaml in this folder)" : echo) + "</pre>\n";

  const std::string page = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Ferro run report: {0}</title>\n"
      "<style>{1}</style>\n</head>\n<body>\n<h1>Ferro run report: {0}</h1>\n<p>Folder: {2}. {3} failed check(s) "
      "with a limit. Units SI unless stated; limits and their sources in docs/assessment.md §5.3 (several are "
      "UNVERIFIED against the standards' text).</p>\n{4}</body>\n</html>\n",
      EscapeHtml(name), kStyle, EscapeHtml(dir), info.failed_checks, body);
  std::ofstream out(info.path, std::ios::binary);
  out << page;
  FERRO_THROW_UNLESS(out.good(), fmt::format("cannot write '{}'", info.path));
  return info;
}

}  // namespace ferro::results
