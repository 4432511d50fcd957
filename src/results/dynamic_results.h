#pragma once
/// @file Result writers of the track dynamics, written as the run goes (a run stopped half-way
/// leaves valid files): DIR/history.csv (time histories of the chosen outputs), DIR/vtk/*.vtk
/// with DIR/track.pvd (a ParaView time series, rewritten after every frame), and the modes and
/// receptance tables.

#include <fstream>
#include <string>
#include <vector>

#include "track/moving_loads.h"
#include "track/track_dynamics.h"
#include "track/track_modes.h"
#include "track/track_model.h"

namespace ferro::results {

/// history.csv. Columns (SI, W frame, z up):
///   t, step, iterations, solves,
///   per moving load L: L_s (position), L_uz, L_uy (rail displacement under the load; NaN off
///   the track), per output point P: P_uz, P_uy, P_vz (velocity), P_slope_z (dz/dx = −θy),
///   per output sleeper S: S_pad_right_fz, S_pad_left_fz (pad force on the rail), S_foundation_fz
///   (ground force on the sleeper).
class DynamicHistoryWriter {
 public:
  /// @throws ferro::Error if the file cannot be opened.
  DynamicHistoryWriter(const track::TrackDynamics& dynamics, const std::string& path);
  /// Appends the row of the current state (flushed every `flush_every` rows).
  void Write(const track::StepReport& report);
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  const track::TrackDynamics* dynamics_;
  std::ofstream out_;
  std::vector<std::string> columns_;
  std::vector<track::SleeperProbe> sleepers_;
  long rows_{0};
};

/// DIR/vtk/track_NNNNNN.vtk frames and DIR/track.pvd.
class VtkSeriesWriter {
 public:
  VtkSeriesWriter(const track::TrackModel& model, const std::string& dir, double deformation_scale);
  void Write(double t, const VecX& u);
  int frames() const { return static_cast<int>(times_.size()); }
  /// The times of the frames written so far; ContinueAfter(times) (before the first Write) takes
  /// up a series an interrupted run wrote, from its checkpoint: the next frame follows them.
  const std::vector<double>& times() const { return times_; }
  void ContinueAfter(std::vector<double> times);

 private:
  const track::TrackModel* model_;
  std::string dir_;
  double scale_;
  std::vector<double> times_;
  std::vector<std::string> files_;
};

/// modes.csv: mode, frequency_hz, label, rail_vertical, rail_lateral, sleeper_vertical.
void WriteModesCsv(const track::TrackModel& model, const track::ModalResult& modes, const std::string& path);

/// receptance.csv: f_hz, then |H| (m/N) and phase (deg) of each curve; resonances.csv: curve,
/// f_hz, magnitude, feature; receptance.json: points, f_pp.
void WriteReceptance(const track::ReceptanceResult& r, const std::string& dir);

}  // namespace ferro::results
