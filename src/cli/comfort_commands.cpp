// The ride-comfort command of `ferro`: comfort. Reads an acceleration record
// (io/acceleration_file.h), evaluates EN 12299 N_MV, Cc and Sperling's Wz (assessment/), writes
// comfort.json and comfort_cc.csv and prints a short table.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "assessment/comfort_report.h"
#include "assessment/comfort_weightings.h"
#include "assessment/ride_comfort.h"
#include "cli/commands.h"
#include "common/diagnostics.h"
#include "common/error.h"
#include "io/acceleration_file.h"

namespace fs = std::filesystem;

namespace {

/* Below this rate the bilinear weightings err by > 0.1 dB at 32 Hz (docs/assessment.md §2.2). */
constexpr double kRecommendedRateHz = 500.0;

struct ComfortOptions {
  std::string record_path;
  std::string out_dir;
  double cc_window_s = 5.0;
  double cc_step_s = 0.1;
};

/* `ferro comfort`: read, check, evaluate, write, print. */
int RunComfort(const ComfortOptions& o) {
  namespace a = ferro::assessment;
  ferro::Diagnostics d;
  ferro::io::AccelerationRecord record;
  ferro::io::ReadAccelerationRecord(o.record_path, &d, &record);
  ferro::cli::ReportDiagnostics(&d);

  a::RideComfortOptions options;
  options.cc_window_s = o.cc_window_s;
  options.cc_step_s = o.cc_step_s;
  const Eigen::Index n = record.t_s.size();
  const double duration = record.t_s[n - 1] - record.t_s[0];
  if (record.fs_hz < a::kMinComfortSamplingRateHz)
    d.Error({o.record_path, 0, 0}, "comfort.record",
            fmt::format("sampling rate too low; expected at least {} Hz (the weightings reach 80 Hz), got {:.6g} Hz",
                        a::kMinComfortSamplingRateHz, record.fs_hz));
  if (static_cast<double>(n) < options.block_s * record.fs_hz - 0.5)
    d.Error(
        {o.record_path, 0, 0}, "comfort.record",
        fmt::format("record too short; expected at least one {} s block ({:.0f} samples), got {} samples ({:.6g} s)",
                    options.block_s, options.block_s * record.fs_hz, n, duration));
  ferro::cli::ReportDiagnostics(&d);
  if (record.fs_hz < kRecommendedRateHz)
    std::cerr << fmt::format(
        "{}: warning: comfort.record: sampled at {:.6g} Hz; the digital weightings deviate from "
        "the analogue EN 12299 ones by more than 0.1 dB above 16-32 Hz below {} Hz "
        "(docs/assessment.md §2.2)\n",
        o.record_path, record.fs_hz, kRecommendedRateHz);

  std::cout << fmt::format("comfort: {} ({} samples at {:.6g} Hz, {:.6g} s from t = {:.6g} s)\n", o.record_path, n,
                           record.fs_hz, duration, record.t_s[0]);
  std::cout << fmt::format("options: block {} s, period {} s, percentile {}, cc window {} s, cc step {} s\n",
                           options.block_s, options.period_s, options.percentile, options.cc_window_s,
                           options.cc_step_s);
  const a::RideComfortResult r =
      a::EvaluateRideComfort(record.fs_hz, record.t_s[0], record.ax_m_s2, record.ay_m_s2, record.az_m_s2, options);

  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec)
    throw ferro::InputError(
        fmt::format("--out: error: cannot create the output directory '{}': {}\n", o.out_dir, ec.message()));
  a::ComfortRecordInfo info;
  info.file = o.record_path;
  info.samples = n;
  info.t0_s = record.t_s[0];
  info.duration_s = duration;
  const std::string json = (fs::path(o.out_dir) / "comfort.json").string();
  const std::string csv = (fs::path(o.out_dir) / "comfort_cc.csv").string();
  a::WriteComfortJson(json, info, options, r);
  a::WriteContinuousComfortCsv(csv, r);

  const a::ComfortPeriod& worst = r.periods[static_cast<size_t>(r.n_mv_period)];
  const char* weighting[3] = {"Wd", "Wd", "Wb"};
  std::cout << "axis  weighting  P95 (m/s2)  r.m.s. (m/s2)  max Cc (m/s2)  Sperling Wz\n";
  for (int i = 0; i < 3; ++i) {
    std::cout << fmt::format("{:<4}  {:<9}  {:>10.4f}  {:>13.4f}  {:>13.4f}  {:>11.3f}\n", "xyz"[i], weighting[i],
                             worst.a_p95_m_s2[i], r.weighted_rms_m_s2[i],
                             r.cc_m_s2.rows() > 0 ? r.cc_m_s2.col(i).maxCoeff() : 0.0, r.wz[i]);
  }
  std::cout << fmt::format("N_MV = {:.3f} ({}; EN 12299 standard method)\n", r.n_mv, a::ComfortScale(r.n_mv));
  if (r.partial)
    std::cout << fmt::format(
        "note: the record holds {} blocks of {} s; EN 12299 evaluates 5 min periods of 60 "
        "blocks, so this N_MV is from a partial period\n",
        r.num_blocks, options.block_s);
  else if (r.periods.size() > 1 || r.unused_blocks > 0)
    std::cout << fmt::format(
        "note: {} periods of 5 min (N_MV above is the largest, period {}); {} trailing blocks "
        "not evaluated\n",
        r.periods.size(), r.n_mv_period, r.unused_blocks);
  std::cout << fmt::format("results: {}, {}\n", json, csv);
  return ferro::cli::kExitOk;
}

}  // namespace

namespace ferro::cli {

void AddComfortCommands(CLI::App& app, std::vector<Command>* commands) {
  auto options = std::make_shared<ComfortOptions>();
  auto* comfort = app.add_subcommand(
      "comfort",
      "Ride comfort of a car-body acceleration record: EN 12299 mean comfort N_MV (standard method: Wd on x and y, "
      "Wb on z, 5 s r.m.s. values, their 95th percentile over 5 min), continuous comfort Cc and Sperling's ride "
      "index Wz per axis. Writes DIR/comfort.json and DIR/comfort_cc.csv; see docs/assessment.md");
  comfort
      ->add_option("ACCEL", options->record_path,
                   "Acceleration record (CSV) with the header t_<unit>,ax_<unit>,ay_<unit>,az_<unit>: time in s or "
                   "ms, accelerations in m_s2, cm_s2 or g, uniformly sampled at 160 Hz or more, at least 5 s")
      ->required();
  comfort->add_option("--out", options->out_dir, "Output directory (created if missing)")->required();
  comfort->add_option("--cc-window", options->cc_window_s, "Continuous comfort window in s (EN 12299: 5)")
      ->check(CLI::Range(0.01, 3600.0));
  comfort->add_option("--cc-step", options->cc_step_s, "Interval between continuous comfort values in s")
      ->check(CLI::Range(0.001, 3600.0));
  commands->push_back({comfort, [options] { return RunComfort(*options); }});
}

}  // namespace ferro::cli
