/// @file Wheelset–track geometries shared by the contact tests.
#pragma once

#include <algorithm>
#include <cmath>

#include <string>

#include "contact/profile_reader.h"
#include "contact/standard_profiles.h"
#include "contact/wheel_rail_contact.h"

namespace ferro::test {

/// S1002 wheels on 60E1 rails inclined 1:40 (Manchester benchmark set-up ), generated
/// profiles, default gauge and back-to-back.
inline contact::WheelsetTrackGeometry S1002On60E1At1To40() {
  contact::WheelsetTrackSetup s;
  s.wheel = {contact::MakeS1002(), contact::MakeS1002()};
  s.rail = {contact::Make60E1(), contact::Make60E1()};
  s.rail_inclination = std::atan(1.0 / 40.0);
  Diagnostics d;
  return contact::WheelsetTrackGeometry::Build(s, &d);
}

/// The Manchester set-up with the benchmark's own SIMPACK profiles (data/profiles/, the rail
/// already inclined 1:40), default gauge and back-to-back; reading problems go to `diagnostics`
/// (and the geometry is then not ok()).
inline contact::WheelsetTrackGeometry ManchesterSimpackGeometry(Diagnostics* diagnostics) {
  const std::string dir = std::string(FERRO_SOURCE_DIR) + "/data/profiles/";
  contact::ProfileReadOptions wheel_options, rail_options;
  rail_options.kind = contact::ProfileKind::kRail;
  const auto w = contact::ReadProfileFile(dir + "MBench_S1002_v3.prw", wheel_options, diagnostics);
  const auto r = contact::ReadProfileFile(dir + "MBench_UIC60_v3.prr", rail_options, diagnostics);
  if (!w || !r) return {};
  contact::WheelsetTrackSetup s;
  s.wheel = {*w, *w};
  s.rail = {*r, *r};
  return contact::WheelsetTrackGeometry::Build(s, diagnostics);
}

/// Sweeps the left wheel laterally from 1e-6·k_from to 1e-6·k_to m in 1 µm steps, at each
/// position lowered by its smallest vertical gap (continuous in y) plus `depth`, rolling at
/// 30 m/s against the nominal left rail; calls fn(y, forces) with the wheel's forces there.
template <class Fn>
void SweepPressedLeftWheel(const contact::WheelsetTrackGeometry& g, const contact::ContactModelParameters& p,
                           int k_from, int k_to, double depth, Fn fn) {
  using namespace contact;
  ContactSearchWorkspace ws;
  ContactMemory memory;
  WheelForces out;
  WheelContacts touching;
  RailState rail;
  rail.X_TR = g.X_TR(Side::kLeft);
  for (int k = k_from; k <= k_to; ++k) {
    WheelsetPose pose;
    pose.y = 1e-6 * k;
    g.CalcWheelContacts(Side::kLeft, RollingState(g, pose, 30.0).X_TS, rail.X_TR, &ws, &touching);
    double vertical_gap = 1e9;
    for (int c = 0; c < touching.count; ++c)
      vertical_gap = std::min(vertical_gap, touching.points[c].gap / std::cos(touching.points[c].contact_angle));
    if (touching.count == 0) vertical_gap = 0.0;
    pose.z = -vertical_gap - depth;
    CalcWheelForces(g, p, Side::kLeft, RollingState(g, pose, 30.0), rail, &ws, &memory, &out);
    fn(pose.y, touching.count, out);
  }
}

}  // namespace ferro::test
