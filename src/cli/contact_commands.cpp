// The wheel–rail contact commands of `ferro`: contact, conicity.

#include <algorithm>
#include <fstream>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.h"
#include "common/diagnostics.h"
#include "common/error.h"
#include "analyses/analyses.h"
#include "io/contact_case_file.h"
#include "results/contact_results.h"
#include "contact/profile.h"
#include "contact/profile_reader.h"
#include "io/track_model_file.h"

namespace fs = std::filesystem;

namespace {

struct ContactOptions {
  std::string case_path;
  std::string out_dir;
  std::vector<std::string> sets;
  bool no_plots = false;
};

/* Loads the case and builds the geometry; every input problem becomes one InputError. */
std::unique_ptr<const ferro::analyses::LoadedContactCase> Load(const ContactOptions& o) {
  ferro::Diagnostics d;
  const std::vector<ferro::schema::Override> overrides = ferro::schema::ParseOverrideArguments(o.sets, &d);
  std::unique_ptr<const ferro::analyses::LoadedContactCase> loaded;
  if (!d.has_errors())
    loaded = ferro::analyses::LoadContactCaseFile(ferro::analyses::ModelSource::File(o.case_path), overrides, &d);
  ferro::cli::ReportDiagnostics(&d);
  return loaded;
}

void Plot(const std::string& mode, const std::string& out_dir) {
  ferro::results::RunPlotScript({"plot_contact.py", {mode, out_dir}, "the CSV results are complete"});
}

/* A wheel off its rail comes from the input (a sweep range beyond the profiles): exit code 2. */
[[noreturn]] void RethrowAsInput(const ferro::contact::NoContactError& e, const ContactOptions& o, const char* key) {
  throw ferro::InputError(fmt::format(
      "{}: error: {}: {}; expected a range the wheel profiles can reach on these rails\n", o.case_path, key, e.what()));
}

int RunContact(const ContactOptions& o) {
  const auto c = Load(o);
  ferro::analyses::MakeOutputDirectory(o.out_dir);
  std::cout << ferro::io::FormatResolvedContactCase(c->spec) << "\n";
  ferro::results::ContactRunSummary summary;
  try {
    summary = ferro::results::RunContactSweep(c->spec, c->geometry, o.out_dir);
  } catch (const ferro::contact::NoContactError& e) {
    RethrowAsInput(e, o, "sweep.lateral_mm");
  }
  std::cout << summary.text;
  std::cout << fmt::format("{} steps, {} contacts in {:.3f} s\n", summary.steps, summary.contacts, summary.seconds);
  if (!o.no_plots) Plot("contact", o.out_dir);
  std::cout << fmt::format("results: {}/contact_sweep.csv, rolling_radius_difference.csv, profiles.csv{}\n", o.out_dir,
                           o.no_plots ? "" : ", contact_points.png, delta_r.png");
  return ferro::cli::kExitOk;
}

int RunConicity(const ContactOptions& o) {
  const auto c = Load(o);
  ferro::analyses::MakeOutputDirectory(o.out_dir);
  std::cout << ferro::io::FormatResolvedContactCase(c->spec) << "\n";
  ferro::results::ContactRunSummary summary;
  try {
    summary = ferro::results::RunConicity(c->spec, c->geometry, o.out_dir);
  } catch (const ferro::contact::NoContactError& e) {
    RethrowAsInput(e, o, "conicity.lateral_range_mm");
  }
  std::cout << summary.text;
  std::cout << fmt::format("Δr(y) at {} positions, conicity in {:.3f} s\n", summary.steps, summary.seconds);
  if (!o.no_plots) Plot("conicity", o.out_dir);
  std::cout << fmt::format("results: {}/conicity.csv, rolling_radius_difference.csv{}\n", o.out_dir,
                           o.no_plots ? "" : ", conicity.png, delta_r.png");
  return ferro::cli::kExitOk;
}

struct ProfileOptions {
  std::string path;
  std::string out_dir;
  std::string kind = "auto";
  std::string format = "auto";
  bool mirror_y = false;
  double smoothing_mm = 0.0;
  bool no_plots = false;
};

/* `ferro profile`: read, convert, validate and describe one profile file. */
int RunProfile(const ProfileOptions& o) {
  namespace c = ferro::contact;
  ferro::Diagnostics d;
  c::ProfileReadOptions ro;
  const std::string ext = fs::path(o.path).extension().string();
  ro.kind = o.kind == "rail" || (o.kind == "auto" && ext == ".prr") ? c::ProfileKind::kRail : c::ProfileKind::kWheel;
  const std::vector<std::string> formats = {"auto", "csv", "en15302", "simpack"};
  ro.format = static_cast<c::ProfileFormat>(std::find(formats.begin(), formats.end(), o.format) - formats.begin());
  ro.mirror_y = o.mirror_y;
  ro.referenced_from = {o.path, 0, 0};
  const auto points = c::ReadProfileFile(o.path, ro, &d);
  for (const auto& item : d.items()) std::cerr << item.Format() << '\n';
  if (!points) throw ferro::InputError("");
  c::ProfileOptions po;
  po.smoothing_length = o.smoothing_mm * 1e-3;
  const c::Profile p = c::Profile::Build(*points, po);
  ferro::analyses::MakeOutputDirectory(o.out_dir);
  const bool wheel = ro.kind == c::ProfileKind::kWheel;
  std::cout << fmt::format(
      "{} profile {} ({} format): {} points, y from {:.3f} to {:.3f} mm, z from {:.3f} to {:.3f} mm "
      "(frame P: y towards the field side, z up{})\n",
      wheel ? "wheel" : "rail", o.path, c::ToString(ro.format), points->y.size(), p.y_min() * 1e3, p.y_max() * 1e3,
      *std::min_element(points->z.begin(), points->z.end()) * 1e3, p.z_top() * 1e3,
      wheel ? ", z = -(radius increment)" : "");
  if (wheel) {
    double y_face = -1e9, z_min = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      const auto q = p.Eval(p.length() * k / 20000.0);
      z_min = std::min(z_min, q.z);
      if (q.z <= -0.010 && q.y < 0.0) y_face = std::max(y_face, q.y);
    }
    std::cout << fmt::format(
        "  flange height {:.3f} mm below the tape circle; flange thickness {:.3f} mm (flange back "
        "at y = {:.3f} mm to the flange face 10 mm below the tape circle)\n",
        -z_min * 1e3, (y_face - p.y_min()) * 1e3, p.y_min() * 1e3);
  } else {
    const double s_g = p.FirstCrossingOfHeight(p.z_top() - 0.014);
    if (s_g >= 0.0)
      std::cout << fmt::format("  top of rail z = {:.4f} mm; gauge point (14 mm below the top) at y = {:.3f} mm\n",
                               p.z_top() * 1e3, p.Eval(s_g).y * 1e3);
  }
  c::ProfilePoints resampled = *points;
  resampled.y.clear();
  resampled.z.clear();
  for (int k = 0; k <= 2000; ++k) {
    const auto q = p.Eval(p.length() * k / 2000.0);
    resampled.y.push_back(q.y);
    resampled.z.push_back(q.z);
  }
  std::ofstream(fs::path(o.out_dir) / "profile.csv")
      << c::FormatProfileCsv(*points, "Converted by `ferro profile` from " + o.path + " (points as read, frame P)");
  std::ofstream(fs::path(o.out_dir) / "profile_spline.csv")
      << c::FormatProfileCsv(resampled, "The interpolating spline of " + o.path + " (2001 points, frame P)");
  if (!o.no_plots) Plot("profile", o.out_dir);
  std::cout << fmt::format("results: {}/profile.csv, profile_spline.csv{}\n", o.out_dir,
                           o.no_plots ? "" : ", profile.png");
  return ferro::cli::kExitOk;
}

}  // namespace

namespace ferro::cli {

void AddContactCommands(CLI::App& app, std::vector<Command>* commands) {
  auto options = std::make_shared<ContactOptions>();
  const std::string set_help =
      "Override a case value, e.g. --set track.gauge_mm=1437 or --set contact.creep_model=polach or "
      "--set wheelset.wheels.left.profile=my_wheel.csv (repeatable; the value is read as YAML)";
  const std::string case_help =
      "Contact case file (YAML): wheel and rail profiles (csv, EN 15302 .dat or SIMPACK .prw/.prr), back-to-back, "
      "gauge, rail inclination, materials and contact laws; see docs/model-format.md (contact case file)";

  auto* contact = app.add_subcommand(
      "contact",
      "Wheel-rail contact sweep: a wheelset with a vertical load per wheel moved through lateral displacements "
      "and yaw angles (e.g. the Manchester contact benchmark A-2.2). For each step and wheel: contact positions on "
      "wheel and rail, contact angle, rolling radius, Hertz semi-axes, normal and creep forces.\n"
      "Writes DIR/contact_sweep.csv, DIR/rolling_radius_difference.csv, DIR/profiles.csv and the PNG plots "
      "DIR/contact_points.png, DIR/delta_r.png. Exit code 0 ok, 1 numerical failure, 2 invalid input");
  contact->add_option("CASE", options->case_path, case_help)->required()->check(CLI::ExistingFile);
  contact->add_option("--out", options->out_dir, "Output directory (created if missing)")->required();
  contact->add_option("--set", options->sets, set_help);
  contact->add_flag("--no-plots", options->no_plots,
                    "Do not make the PNG plots (they need /usr/bin/python3 with matplotlib)");
  commands->push_back({contact, [options] { return RunContact(*options); }});

  auto* conicity = app.add_subcommand(
      "conicity",
      "Equivalent conicity tan(gamma_e) versus amplitude by the method of EN 15302: the rolling-radius difference "
      "delta_r(y) of the wheel profiles translated laterally over the rails (rigid contact, zero yaw, zero roll), "
      "and for each amplitude the wavelength of the kinematic oscillation it drives (the standard's reference "
      "procedure); harmonic linearisation and linear regression beside it.\n"
      "Writes DIR/rolling_radius_difference.csv, DIR/conicity.csv and the PNG plots DIR/conicity.png, "
      "DIR/delta_r.png. Exit code 0 ok, 1 numerical failure, 2 invalid input");
  conicity->add_option("CASE", options->case_path, case_help)->required()->check(CLI::ExistingFile);
  conicity->add_option("--out", options->out_dir, "Output directory (created if missing)")->required();
  conicity->add_option("--set", options->sets, set_help);
  conicity->add_flag("--no-plots", options->no_plots,
                     "Do not make the PNG plots (they need /usr/bin/python3 with matplotlib)");
  commands->push_back({conicity, [options] { return RunConicity(*options); }});

  auto popt = std::make_shared<ProfileOptions>();
  auto* profile = app.add_subcommand(
      "profile",
      "Read one wheel or rail profile file (csv, EN 15302 .dat, SIMPACK .prw/.prr), apply its format's conventions, "
      "validate it (loops, unsorted or duplicated points, too few points) and describe it (wheel: flange height and "
      "thickness; rail: top and gauge point). Writes DIR/profile.csv (points in Ferro's frame P, mm), "
      "DIR/profile_spline.csv and DIR/profile.png (with curvature). Exit code 0 ok, 2 invalid input");
  profile->add_option("FILE", popt->path, "Profile file")->required()->check(CLI::ExistingFile);
  profile->add_option("--out", popt->out_dir, "Output directory (created if missing)")->required();
  profile->add_option("--kind", popt->kind, "wheel, rail, or auto (.prr is a rail, anything else a wheel)")
      ->check(CLI::IsMember({"auto", "wheel", "rail"}));
  profile->add_option("--format", popt->format, "auto (by extension), csv, en15302 or simpack")
      ->check(CLI::IsMember({"auto", "csv", "en15302", "simpack"}));
  profile->add_flag("--mirror-y", popt->mirror_y, "Mirror y (for files written for the other side)");
  profile->add_option("--smoothing-mm", popt->smoothing_mm, "Gaussian smoothing length in mm (0: interpolate)")
      ->check(CLI::Range(0.0, 5.0));
  profile->add_flag("--no-plots", popt->no_plots, "Do not make the PNG plot");
  commands->push_back({profile, [popt] { return RunProfile(*popt); }});
}

}  // namespace ferro::cli
