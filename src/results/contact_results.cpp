#include "results/contact_results.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"

namespace ferro::results {
namespace {

namespace fs = std::filesystem;
using contact::Side;

constexpr double kRadToDeg = 57.29577951308232;

std::string Commented(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out += "# " + line + "\n";
  return out;
}

std::ofstream Open(const std::string& out_dir, const std::string& name) {
  const std::string path = (fs::path(out_dir) / name).string();
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("--out: error: cannot write '{}'\n", path));
  return f;
}

/* Δr(y) on [−range, range] (rigid contact, zero yaw), written to the csv. */
void WriteDeltaR(const io::ContactCaseSpec& spec, const contact::WheelsetTrackGeometry& g, double range, double step,
                 const std::string& out_dir, std::vector<double>* ys, std::vector<double>* dr) {
  const int n = static_cast<int>(std::round(range / step));
  contact::ContactSearchWorkspace ws;
  std::array<contact::WheelContacts, 2> c;
  auto f = Open(out_dir, "rolling_radius_difference.csv");
  f << Commented(io::FormatResolvedContactCase(spec));
  f << "y_mm,delta_r_mm,r_left_mm,r_right_mm,y_wheel_left_mm,y_wheel_right_mm,y_rail_left_mm,y_rail_right_mm\n";
  // From the centre outwards in both directions, so that the warm start follows continuously.
  std::vector<std::array<double, 8>> rows(2 * n + 1);
  for (int dir : {1, -1}) {
    ws = contact::ContactSearchWorkspace{};
    for (int k = 0; k <= n; ++k) {
      const int idx = n + dir * k;
      const double y = (idx - n) * step;
      contact::SolveRigidContact(g, y, 0.0, &ws, &c, contact::RigidSeat::kLevelWheels);  // EN 15302's Δr
      const auto& l = c[0].points[0];
      const auto& r = c[1].points[0];
      rows[idx] = {y,
                   l.rolling_radius - r.rolling_radius,
                   l.rolling_radius,
                   r.rolling_radius,
                   l.y_wheel,
                   r.y_wheel,
                   l.y_rail,
                   r.y_rail};
    }
  }
  ys->clear();
  dr->clear();
  for (const auto& row : rows) {
    ys->push_back(row[0]);
    dr->push_back(row[1]);
    f << fmt::format("{:.4f},{:.6f},{:.6f},{:.6f},{:.4f},{:.4f},{:.4f},{:.4f}\n", row[0] * 1e3, row[1] * 1e3,
                     row[2] * 1e3, row[3] * 1e3, row[4] * 1e3, row[5] * 1e3, row[6] * 1e3, row[7] * 1e3);
  }
}

}  // namespace

ContactRunSummary RunContactSweep(const io::ContactCaseSpec& spec, const contact::WheelsetTrackGeometry& g,
                                  const std::string& out_dir) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ContactRunSummary summary;
  const std::vector<double> ys = spec.sweep.Lateral();
  auto f = Open(out_dir, "contact_sweep.csv");
  f << Commented(io::FormatResolvedContactCase(spec));
  f << "step,y_mm,yaw_mrad,z_mm,roll_mrad,wheel,contact,y_wheel_mm,y_rail_mm,x_T_mm,y_T_mm,z_T_mm,contact_angle_deg,"
       "rolling_radius_mm,penetration_mm,a_mm,b_mm,N,Fx,Fy,Mz,xi_x,xi_y,phi_per_m,fx_T,fy_T,fz_T,area_mm2,p_max_MPa,"
       "pressure_centre_mm\n";
  contact::ContactSearchWorkspace ws;
  std::string table =
      "  step   y [mm]  yaw [mrad] | left: angle [deg]  r [mm]   N [kN] | right: angle [deg]  r [mm]   N [kN]\n";
  for (size_t k = 0; k < ys.size(); ++k) {
    const double yaw = spec.sweep.YawAt(static_cast<int>(k), static_cast<int>(ys.size()));
    std::array<contact::WheelForces, 2> forces;
    contact::WheelsetPose pose;
    try {
      pose = contact::SolveLoadedContact(g, spec.parameters, ys[k], yaw, spec.sweep.wheel_load, spec.sweep.speed, &ws,
                                         &forces);
    } catch (const contact::NoContactError& e) {
      throw contact::NoContactError(fmt::format("sweep step {}: {}", k, e.what()));
    } catch (const NumericalError& e) {
      throw NumericalError(fmt::format("sweep step {}: {}", k, e.what()));
    }
    std::string line = fmt::format("  {:4d} {:8.3f} {:10.3f} |", k, ys[k] * 1e3, yaw * 1e3);
    for (int i = 0; i < 2; ++i) {
      const auto& wf = forces[i];
      for (int c = 0; c < wf.count; ++c) {
        const auto& cf = wf.contacts[c];
        const auto& pt = cf.point;
        const Vec3 p = 0.5 * (pt.p_TCw + pt.p_TCr);
        f << fmt::format(
            "{},{:.4f},{:.4f},{:.6f},{:.6f},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.6f},{:.4f},{:.4f}"
            ",{:.3f},"
            "{:.3f},{:.3f},{:.5f},{:.6e},{:.6e},{:.6e},{:.3f},{:.3f},{:.3f},{:.4f},{:.3f},{:.4f}\n",
            k, ys[k] * 1e3, yaw * 1e3, pose.z * 1e3, pose.roll * 1e3, i == 0 ? "left" : "right", c, pt.y_wheel * 1e3,
            pt.y_rail * 1e3, p.x() * 1e3, p.y() * 1e3, p.z() * 1e3, pt.contact_angle * kRadToDeg,
            pt.rolling_radius * 1e3, cf.penetration * 1e3, cf.a * 1e3, cf.b * 1e3, cf.normal_force, cf.creep.fx,
            cf.creep.fy, cf.creep.mz, cf.xi_x, cf.xi_y, cf.phi, cf.f_T.x(), cf.f_T.y(), cf.f_T.z(), cf.area * 1e6,
            cf.max_pressure * 1e-6, cf.pressure_centre * 1e3);
        ++summary.contacts;
      }
      const auto& main = wf.contacts[0];
      line += fmt::format(" {:8.2f}{} {:10.3f} {:8.3f} |", main.point.contact_angle * kRadToDeg,
                          wf.count > 1 ? "*" : " ", main.point.rolling_radius * 1e3, main.normal_force * 1e-3);
    }
    table += line + "\n";
    ++summary.steps;
  }
  // Profiles in T with the wheelset centred (rigid contact), for the plots.
  {
    std::array<contact::WheelContacts, 2> c;
    contact::ContactSearchWorkspace ws0;
    const auto pose = contact::SolveRigidContact(g, 0.0, 0.0, &ws0, &c);
    const auto X_TS = g.PoseToTransform(pose);
    auto pf = Open(out_dir, "profiles.csv");
    pf << "curve,y_mm,z_mm\n";
    for (int i = 0; i < 2; ++i) {
      const Side side = static_cast<Side>(i);
      const double sg = contact::SideSign(side);
      const auto& w = g.wheel(side);
      const auto& r = g.rail(side);
      for (int k = 0; k <= 600; ++k) {
        const auto q = w.Eval(w.length() * k / 600.0);
        const Vec3 p = X_TS * Vec3(0.0, sg * (g.tape_offset(side) + q.y), -(g.nominal_radius(side) - q.z));
        pf << fmt::format("wheel_{},{:.5f},{:.5f}\n", contact::ToString(side), p.y() * 1e3, p.z() * 1e3);
      }
      for (int k = 0; k <= 600; ++k) {
        const auto q = r.Eval(r.length() * k / 600.0);
        const Vec3 p = g.X_TR(side) * Vec3(0.0, sg * q.y, q.z);
        pf << fmt::format("rail_{},{:.5f},{:.5f}\n", contact::ToString(side), p.y() * 1e3, p.z() * 1e3);
      }
    }
  }
  std::vector<double> ys_dr, dr;
  const double range = std::max(std::abs(spec.sweep.lateral_from), std::abs(spec.sweep.lateral_to));
  WriteDeltaR(spec, g, range, 0.1e-3, out_dir, &ys_dr, &dr);
  summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  summary.text =
      table +
      "  (* two-point contact on that wheel; angle, r and N of the contact with the deepest penetration first)\n";
  return summary;
}

ContactRunSummary RunConicity(const io::ContactCaseSpec& spec, const contact::WheelsetTrackGeometry& g,
                              const std::string& out_dir) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ContactRunSummary summary;
  std::vector<double> ys, dr;
  WriteDeltaR(spec, g, spec.conicity.lateral_range, spec.conicity.lateral_step, out_dir, &ys, &dr);
  std::vector<double> amps;
  for (double a = spec.conicity.amplitude_from; a <= spec.conicity.amplitude_to + 1e-12;
       a += spec.conicity.amplitude_step)
    amps.push_back(a);
  using contact::ConicityMethod;
  std::vector<double> centres, centres_harmonic, centres_regression;
  const auto tan_ge = contact::CalcEquivalentConicity(ys, dr, amps, ConicityMethod::kNonlinearIntegration, &centres);
  const auto tan_ge_harmonic =
      contact::CalcEquivalentConicity(ys, dr, amps, ConicityMethod::kHarmonicLinearisation, &centres_harmonic);
  const auto tan_ge_regression =
      contact::CalcEquivalentConicity(ys, dr, amps, ConicityMethod::kLinearRegression, &centres_regression);
  auto f = Open(out_dir, "conicity.csv");
  f << Commented(io::FormatResolvedContactCase(spec));
  // tan_gamma_e: EN 15302's reference procedure (nonlinear integration); the oscillation runs
  // over [centre − amplitude, centre + amplitude].
  f << "amplitude_mm,tan_gamma_e,centre_mm,tan_gamma_e_harmonic,centre_harmonic_mm,tan_gamma_e_regression\n";
  std::string table = "  amplitude [mm]  tan(gamma_e)  centre [mm]  harmonic  regression\n";
  for (size_t k = 0; k < amps.size(); ++k) {
    f << fmt::format("{:.4f},{:.6f},{:.5f},{:.6f},{:.5f},{:.6f}\n", amps[k] * 1e3, tan_ge[k], centres[k] * 1e3,
                     tan_ge_harmonic[k], centres_harmonic[k] * 1e3, tan_ge_regression[k]);
    table += fmt::format("  {:14.3f} {:12.4f} {:12.4f} {:9.4f} {:11.4f}\n", amps[k] * 1e3, tan_ge[k], centres[k] * 1e3,
                         tan_ge_harmonic[k], tan_ge_regression[k]);
  }
  if (std::any_of(tan_ge.begin(), tan_ge.end(), [](double v) { return std::isnan(v); }))
    table +=
        "  nan: no kinematic oscillation of that amplitude (EN 15302's reference procedure); where the harmonic and\n"
        "  regression values are negative, the rolling-radius difference falls with y (negative conicity)\n";
  summary.steps = static_cast<int>(ys.size());
  summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  summary.text = table;
  return summary;
}

}  // namespace ferro::results
