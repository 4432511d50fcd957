#include "assessment/comfort_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/error.h"

namespace ferro::assessment {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};
constexpr const char* kComfortWeighting[3] = {"Wd", "Wd", "Wb"};
constexpr const char* kSperlingWeighting[3] = {"B lateral", "B lateral", "B vertical"};

nlohmann::ordered_json PerAxis(const RideComfortResult& r, const Vec3& v) {
  nlohmann::ordered_json j;
  for (int i = 0; i < 3; ++i)
    j[kAxisNames[i]] = r.has_axis[i] && std::isfinite(v[i]) ? nlohmann::ordered_json(v[i]) : nullptr;
  return j;
}

}  // namespace

void WriteComfortJson(const std::string& path, const ComfortRecordInfo& info, const RideComfortOptions& options,
                      const RideComfortResult& r) {
  nlohmann::ordered_json j;
  j["standard"] = "EN 12299:2009 mean comfort, standard method (N_MV); continuous comfort Cc; Sperling Wz";
  j["units"] = "SI: accelerations m/s^2, times s, frequencies Hz; N_MV and Wz dimensionless";
  j["input"] = {{"file", info.file},
                {"samples", info.samples},
                {"sampling_rate_hz", r.fs_hz},
                {"t0_s", info.t0_s},
                {"duration_s", info.duration_s}};
  j["options"] = {{"block_s", options.block_s},
                  {"period_s", options.period_s},
                  {"percentile", options.percentile},
                  {"cc_window_s", options.cc_window_s},
                  {"cc_step_s", options.cc_step_s}};
  nlohmann::ordered_json weighting;
  nlohmann::ordered_json sperling;
  for (int i = 0; i < 3; ++i) {
    weighting[kAxisNames[i]] = kComfortWeighting[i];
    sperling[kAxisNames[i]] = kSperlingWeighting[i];
  }
  j["weighting"] = weighting;
  j["sperling_weighting"] = sperling;
  j["n_mv"] = r.n_mv;
  j["n_mv_scale"] = std::string(ComfortScale(r.n_mv));
  j["n_mv_period"] = r.n_mv_period;
  j["partial_period"] = r.partial;
  j["num_blocks"] = r.num_blocks;
  j["unused_blocks"] = r.unused_blocks;
  const ComfortPeriod& worst = r.periods.at(static_cast<size_t>(r.n_mv_period));
  j["p95_m_s2"] = PerAxis(r, worst.a_p95_m_s2);
  j["weighted_rms_m_s2"] = PerAxis(r, r.weighted_rms_m_s2);
  j["wz"] = PerAxis(r, r.wz);
  nlohmann::ordered_json periods = nlohmann::ordered_json::array();
  for (const ComfortPeriod& p : r.periods) {
    periods.push_back({{"t_start_s", p.t_start_s},
                       {"t_end_s", p.t_end_s},
                       {"num_blocks", p.num_blocks},
                       {"p95_m_s2", PerAxis(r, p.a_p95_m_s2)},
                       {"n_mv", p.n_mv}});
  }
  j["periods"] = periods;
  nlohmann::ordered_json blocks = nlohmann::ordered_json::array();
  for (Eigen::Index k = 0; k < r.block_rms_m_s2.rows(); ++k) {
    blocks.push_back({{"t_end_s", r.block_end_t_s[k]}, {"rms_m_s2", PerAxis(r, r.block_rms_m_s2.row(k).transpose())}});
  }
  j["blocks_5s"] = blocks;

  std::ofstream out(path);
  out << j.dump(2) << '\n';
  FERRO_THROW_UNLESS(out.good(), fmt::format("cannot write '{}'", path));
}

void WriteContinuousComfortCsv(const std::string& path, const RideComfortResult& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  FERRO_THROW_UNLESS(f != nullptr, fmt::format("cannot write '{}'", path));
  std::fputs("t_s", f);
  for (int i = 0; i < 3; ++i)
    if (r.has_axis[i]) std::fprintf(f, ",cc_%s_m_s2", kAxisNames[i]);
  std::fputc('\n', f);
  for (Eigen::Index k = 0; k < r.cc_t_s.size(); ++k) {
    std::fprintf(f, "%.6f", r.cc_t_s[k]);
    for (int i = 0; i < 3; ++i)
      if (r.has_axis[i]) std::fprintf(f, ",%.6e", r.cc_m_s2(k, i));
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  const bool closed = std::fclose(f) == 0;
  FERRO_THROW_UNLESS(ok && closed, fmt::format("cannot write '{}'", path));
}

}  // namespace ferro::assessment
