// `ferro track-geometry MODEL --out DIR`: the track's geometry as the simulation sees it —
// curvature, heading, cant, rail distance and grade from the rail tables, the four irregularity
// components and both rails with them, the PSD of every synthetic irregularity against its
// target spectrum, the mesh as VTK, a summary and PNG plots (docs/geometry.md §3.6).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/error.h"
#include "results/static_results.h"
#include "track/alignment.h"
#include "track/irregularities.h"
#include "track/rail_curve.h"

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr long kMaxRows = 2'000'000;

struct GeometryOptions {
  std::string model_path;
  std::string out_dir;
  std::vector<std::string> sets;
  double spacing = 0.25;
  bool no_plots = false;
};

std::ofstream OpenOutput(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw ferro::Error(fmt::format("cannot write '{}'", path.string()));
  return out;
}

/* Largest power of two ≤ n/2 (so that the Welch estimate averages ≥ 3 half-overlapping
   segments), at least 16; 0 if the record is too short. */
int WelchSegment(size_t n) {
  int m = 16;
  if (n < 32) return 0;
  while (static_cast<size_t>(2 * m) <= n / 2) m *= 2;
  return m;
}

struct Stats {
  double rms{0.0}, max_abs{0.0};
};
Stats Statistics(const std::vector<double>& x) {
  Stats s;
  for (double v : x) {
    s.rms += v * v;
    s.max_abs = std::max(s.max_abs, std::abs(v));
  }
  if (!x.empty()) s.rms = std::sqrt(s.rms / static_cast<double>(x.size()));
  return s;
}

int RunTrackGeometry(const GeometryOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (!(o.spacing > 0.0) || !std::isfinite(o.spacing))
    throw ferro::InputError(fmt::format("--spacing: error: expected a sample spacing > 0 m, got {}\n", o.spacing));
  const ferro::cli::LoadedTrack loaded = ferro::cli::LoadTrack(o.model_path, o.sets);
  const auto& spec = loaded.spec;
  const auto model = ferro::analyses::BuildTrackModel(spec);
  const double length = model.length();

  ferro::Diagnostics diagnostics;
  const auto field = ferro::track::IrregularityField::Build(spec.irregularities, 0.0, length, &diagnostics);
  ferro::cli::ReportDiagnostics(&diagnostics);
  const auto t_build = Clock::now();

  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec)
    throw ferro::InputError(
        fmt::format("--out: error: cannot create the output directory '{}': {}\n", o.out_dir, ec.message()));
  const fs::path out(o.out_dir);

  // 1. geometry.csv: design geometry from the rail tables, irregularities, rails with them.
  const ferro::track::RailCurve right(spec.geometry.right), left(spec.geometry.left);
  const double cells = std::ceil(length / o.spacing - 1e-9);
  if (cells + 1 > static_cast<double>(kMaxRows))
    throw ferro::InputError(fmt::format("--spacing: error: {} m gives {} rows for a {} m track; expected at most {}\n",
                                        o.spacing, cells + 1, length, kMaxRows));
  const int rows = static_cast<int>(cells) + 1;
  const double ds = length / cells;
  // Derivatives of the centreline by central differences over ±h (h ≪ any radius of curvature,
  // ≫ the rounding of the positions).
  const double h = std::min(0.5, 0.25 * length);  // 2h ≤ length/2 for the end stencils
  const auto centre = [&](double s) {
    const double c = std::clamp(s, 0.0, length);
    return ferro::Vec3(0.5 * (right.Evaluate(c).p_W + left.Evaluate(c).p_W));
  };
  // From design data, curvature, heading and grade are the alignment's own (exact): the midpoint
  // of the rails moves inward by e(1 − cos φ)/2 on a cant ramp rotated about the low rail, which
  // kinks at the ramp's end and would show as a spurious curvature spike there.
  std::optional<ferro::track::Alignment> alignment;
  if (spec.geometry.from_alignment) {
    ferro::Diagnostics alignment_diagnostics;
    alignment.emplace();
    if (!alignment->Init(spec.geometry.alignment, &alignment_diagnostics)) alignment.reset();
  }
  std::ofstream g = OpenOutput(out / "geometry.csv");
  g << "s,curvature,heading,cant,rail_distance,grade,vertical_profile,alignment,cross_level,gauge,"
       "right_x,right_y,right_z,left_x,left_y,left_z,twist_3m\n";
  // Twist on a 3 m base (EN 13848-1's short base): the change of the rails' height difference
  // z_right − z_left, irregularities included, over the 3 m behind s, divided by 3 m (m/m).
  constexpr double kTwistBase = 3.0;
  const auto height_difference = [&](double at) {
    const auto r = right.Evaluate(at), l = left.Evaluate(at);
    const auto o_r = field.Rail(0, at), o_l = field.Rail(1, at);
    return (r.p_W + o_r.lateral * r.R_WT.col(1) + o_r.vertical * r.R_WT.col(2)).z() -
           (l.p_W + o_l.lateral * l.R_WT.col(1) + o_l.vertical * l.R_WT.col(2)).z();
  };
  double twist_max = 0.0, twist_at = 0.0;
  double k_min = 1e300, k_max = -1e300, cant_min = 1e300, cant_max = -1e300, d_min = 1e300, d_max = -1e300;
  std::vector<double> comp[4];
  for (auto& c : comp) c.reserve(static_cast<size_t>(rows));
  for (int i = 0; i < rows; ++i) {
    const double s = i == rows - 1 ? length : i * ds;
    // Second-order stencils: central inside, one-sided (three points) at the ends.
    ferro::Vec3 d1, d2;
    if (s - h < 0.0 || s + h > length) {
      const double step = s - h < 0.0 ? h : -h;
      const ferro::Vec3 p0 = centre(s), p1 = centre(s + step), p2 = centre(s + 2 * step);
      d1 = (-3.0 * p0 + 4.0 * p1 - p2) / (2.0 * step);
      d2 = (p0 - 2.0 * p1 + p2) / (h * h);
    } else {
      const ferro::Vec3 pa = centre(s - h), pm = centre(s), pb = centre(s + h);
      d1 = (pb - pa) / (2.0 * h);
      d2 = (pb - 2.0 * pm + pa) / (h * h);
    }
    const double horizontal = std::hypot(d1.x(), d1.y());
    double curvature = (d1.x() * d2.y() - d1.y() * d2.x()) / std::pow(horizontal, 3);  // > 0 turning left
    double heading = std::atan2(d1.y(), d1.x());
    double grade = d1.z() / horizontal;
    if (alignment) {
      const ferro::track::AlignmentPoint a = alignment->Evaluate(std::min(s, alignment->length()));
      curvature = a.curvature;
      heading = a.heading;
      grade = a.gradient;
    }
    const auto fr = right.Evaluate(s), fl = left.Evaluate(s);
    // D as in the model file (cant_mm): the right rail's height over the left's, as built.
    const double cant = fr.p_W.z() - fl.p_W.z();
    const double rail_distance = (fl.p_W - fr.p_W).norm();
    const auto irr = field.Evaluate(s);
    const auto orr = field.Rail(0, s), orl = field.Rail(1, s);
    // Offsets are along each rail's own n (lateral, left) and b (up) directions.
    const ferro::Vec3 xr = fr.p_W + orr.lateral * fr.R_WT.col(1) + orr.vertical * fr.R_WT.col(2);
    const ferro::Vec3 xl = fl.p_W + orl.lateral * fl.R_WT.col(1) + orl.vertical * fl.R_WT.col(2);
    double twist = std::nan("");  // undefined within the first base length
    if (s >= kTwistBase - 1e-9) {
      twist = (height_difference(s) - height_difference(s - kTwistBase)) / kTwistBase;
      if (std::abs(twist) > std::abs(twist_max)) twist_max = twist, twist_at = s;
    }
    g << fmt::format(
        "{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9f},{:.9f},{:.9f},{:.9f},"
        "{:.9f},{:.9f},{:.9e}\n",
        s, curvature, heading, cant, rail_distance, grade, irr.vertical_profile, irr.alignment, irr.cross_level,
        irr.gauge, xr.x(), xr.y(), xr.z(), xl.x(), xl.y(), xl.z(), twist);
    comp[0].push_back(irr.vertical_profile);
    comp[1].push_back(irr.alignment);
    comp[2].push_back(irr.cross_level);
    comp[3].push_back(irr.gauge);
    k_min = std::min(k_min, curvature), k_max = std::max(k_max, curvature);
    cant_min = std::min(cant_min, cant), cant_max = std::max(cant_max, cant);
    d_min = std::min(d_min, rail_distance), d_max = std::max(d_max, rail_distance);
  }
  g.close();
  if (!g) throw ferro::Error("cannot write geometry.csv");

  // 2. psd.csv: each synthetic contribution regenerated alone (untapered) on the field's grid.
  nlohmann::json synthetic = nlohmann::json::array();
  std::ofstream p = OpenOutput(out / "psd.csv");
  p << "source,component,omega,psd_estimate,psd_target,in_band\n";
  for (size_t i = 0; i < spec.irregularities.synthetic.size() && !field.empty(); ++i) {
    auto syn = spec.irregularities.synthetic[i];
    syn.sample_spacing = field.grid_spacing();
    const int n = static_cast<int>(std::lround(length / syn.sample_spacing)) + 1;
    const double w0 = 2 * kPi / syn.wavelength_max, w1 = 2 * kPi / syn.wavelength_min;
    nlohmann::json js = {{"source", i},
                         {"spectrum", ferro::track::SpectrumName(syn.spectrum)},
                         {"wavelength_min", syn.wavelength_min},
                         {"wavelength_max", syn.wavelength_max},
                         {"seed", syn.seed},
                         {"scale", syn.scale},
                         {"components", nlohmann::json::array()}};
    if (syn.spectrum == ferro::track::IrregularitySpectrum::kFra) js["fra_class"] = syn.fra_class;
    for (const auto component : syn.components) {
      const std::vector<double> x = ferro::track::GenerateIrregularity(syn, component, 0.0, n);
      const int m = WelchSegment(x.size());
      const auto est = m > 0 ? ferro::track::EstimatePsdWelch(x, syn.sample_spacing, m) : ferro::track::PsdEstimate{};
      for (size_t j = 0; j < est.omega.size(); ++j) {
        const double w = est.omega[j];
        const double target =
            syn.scale * syn.scale * ferro::track::IrregularityPsd(syn.spectrum, syn.fra_class, component, w);
        p << fmt::format("{},{},{:.9e},{:.9e},{:.9e},{}\n", i, ferro::track::ComponentName(component), w, est.psd[j],
                         target, (w >= w0 && w <= w1) ? 1 : 0);
      }
      const double variance = syn.scale * syn.scale *
                              ferro::track::IrregularityBandVariance(syn.spectrum, syn.fra_class, component, w0, w1);
      const Stats st = Statistics(x);
      // EN 13848-1 bands: σ of the spectrum (scale²·∫S over the band ∩ the spec's band) and of
      // this realisation band-passed (DFT, bins outside the band zeroed), mm.
      namespace tr = ferro::track;
      const auto band = [&](double lo, double hi) {
        return nlohmann::json{{"spectral", 1e3 * tr::IrregularityBandSigma(syn, component, lo, hi)},
                              {"realised", 1e3 * tr::BandPassSigma(x, syn.sample_spacing, lo, hi)}};
      };
      js["components"].push_back({{"component", tr::ComponentName(component)},
                                  {"rms", st.rms},
                                  {"rms_target", std::sqrt(variance)},
                                  {"max_abs", st.max_abs},
                                  {"sigma_D1_mm", band(tr::kBandD1Min, tr::kBandD1Max)},
                                  {"sigma_D2_mm", band(tr::kBandD2Min, tr::kBandD2Max)},
                                  {"welch_segment_samples", m}});
    }
    synthetic.push_back(js);
  }
  p.close();
  if (!p) throw ferro::Error("cannot write psd.csv");

  // 3. The mesh (node positions as the preprocessor built them).
  ferro::results::WriteTrackVtk(model, ferro::VecX::Zero(model.mesh().num_dofs()), 0.0,
                                (out / "track_mesh.vtk").string());
  const auto t_end = Clock::now();

  // 4. summary.json.
  nlohmann::json components = nlohmann::json::object();
  const char* names[4] = {"vertical_profile", "alignment", "cross_level", "gauge"};
  for (int c = 0; c < 4; ++c) {
    const Stats st = Statistics(comp[c]);
    // Band-passed σ of the component on the track (taper and measured records included), mm.
    namespace tr = ferro::track;
    components[names[c]] = {{"rms", st.rms},
                            {"max_abs", st.max_abs},
                            {"sigma_D1_mm", 1e3 * tr::BandPassSigma(comp[c], ds, tr::kBandD1Min, tr::kBandD1Max)},
                            {"sigma_D2_mm", 1e3 * tr::BandPassSigma(comp[c], ds, tr::kBandD2Min, tr::kBandD2Max)}};
  }
  nlohmann::json j = {{"model", {{"file", o.model_path}, {"name", spec.name}, {"length", length}}},
                      {"geometry",
                       {{"samples", rows},
                        {"spacing", ds},
                        {"curvature_min", k_min},
                        {"curvature_max", k_max},
                        {"cant_min", cant_min},
                        {"cant_max", cant_max},
                        {"rail_distance_min", d_min},
                        {"rail_distance_max", d_max},
                        {"twist_3m_max_abs", std::abs(twist_max)},
                        {"twist_3m_max_at", twist_at}}},
                      {"irregularities",
                       {{"present", !field.empty()},
                        {"grid_spacing", field.grid_spacing()},
                        {"taper_length", spec.irregularities.taper_length},
                        {"measured_records", spec.irregularities.measured.size()},
                        {"components_on_track", components},
                        {"synthetic", synthetic}}},
                      {"units", "SI: m, rad, 1/m; PSD in m^2/(rad/m), one-sided, omega in rad/m"},
                      {"timings",
                       {{"build", std::chrono::duration<double>(t_build - t0).count()},
                        {"write", std::chrono::duration<double>(t_end - t_build).count()}}},
                      {"files", {"geometry.csv", "psd.csv", "track_mesh.vtk", "summary.json"}},
                      {"resolved_model", loaded.resolved}};
  std::ofstream js = OpenOutput(out / "summary.json");
  js << j.dump(2) << '\n';
  js.close();
  if (!js) throw ferro::Error("cannot write summary.json");

  std::cout << fmt::format(
      "track {} m, {} rows every {:.4g} m; curvature [{:.4g}, {:.4g}] 1/m, cant [{:.4g}, {:.4g}] m\n", length, rows, ds,
      k_min, k_max, cant_min, cant_max);
  for (int c = 0; c < 4; ++c) {
    const Stats st = Statistics(comp[c]);
    const auto& jc = components[names[c]];
    if (st.max_abs > 0.0)
      std::cout << fmt::format(
          "  {}: RMS {:.3f} mm, max |.| {:.3f} mm, σ_D1 (3–25 m) {:.3f} mm, "
          "σ_D2 (25–70 m) {:.3f} mm\n",
          names[c], 1e3 * st.rms, 1e3 * st.max_abs, jc["sigma_D1_mm"].get<double>(), jc["sigma_D2_mm"].get<double>());
  }
  for (const auto& s : synthetic)
    for (const auto& c : s["components"])
      std::cout << fmt::format(
          "  synthetic[{}] {} {}: RMS {:.3f} mm (target sqrt(∫S dΩ) {:.3f} mm); σ_D1 {:.3f} mm "
          "(spectrum {:.3f} mm), σ_D2 {:.3f} mm (spectrum {:.3f} mm)\n",
          s["source"].get<size_t>(), s["spectrum"].get<std::string>(), c["component"].get<std::string>(),
          1e3 * c["rms"].get<double>(), 1e3 * c["rms_target"].get<double>(), c["sigma_D1_mm"]["realised"].get<double>(),
          c["sigma_D1_mm"]["spectral"].get<double>(), c["sigma_D2_mm"]["realised"].get<double>(),
          c["sigma_D2_mm"]["spectral"].get<double>());
  bool plots = !o.no_plots;
  if (plots) {
    plots = ferro::results::RunPlotScript(
        {"plot_track_geometry.py", {o.out_dir}, "the CSV, JSON and VTK results are complete"});
  }
  std::cout << fmt::format("results: {}/geometry.csv, psd.csv, track_mesh.vtk, summary.json{}\n", o.out_dir,
                           plots ? ", geometry.png, irregularities.png, psd.png" : "");
  return ferro::cli::kExitOk;
}

}  // namespace

namespace ferro::cli {

/// track-geometry (track_geometry_commands.cpp).
void AddTrackGeometryCommands(CLI::App& app, std::vector<Command>* commands) {
  auto options = std::make_shared<GeometryOptions>();
  auto* cmd = app.add_subcommand(
      "track-geometry",
      "The track's geometry and irregularities: curvature, heading, cant, rail distance, grade, the four irregularity\n"
      "components and both rails (DIR/geometry.csv), the PSD of each synthetic irregularity against its target\n"
      "(DIR/psd.csv), the mesh (DIR/track_mesh.vtk), DIR/summary.json and PNG plots");
  cmd->add_option("MODEL", options->model_path, "Track model file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out_dir, "Output directory (created if missing)")->required();
  cmd->add_option("--set", options->sets,
                  "Override a model value, e.g. --set irregularities.synthetic[0].seed=7 (repeatable; the value is "
                  "read as YAML)");
  cmd->add_option("--spacing", options->spacing, "Spacing of the rows of geometry.csv in m (default 0.25)");
  cmd->add_flag("--no-plots", options->no_plots,
                "Do not make the PNG plots (they need /usr/bin/python3 with matplotlib)");
  commands->push_back({cmd, [options] { return RunTrackGeometry(*options); }});
}

}  // namespace ferro::cli
