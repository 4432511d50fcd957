#include "results/dynamic_results.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "common/error.h"
#include "results/static_results.h"

namespace ferro::results {
namespace fs = std::filesystem;

DynamicHistoryWriter::DynamicHistoryWriter(const track::TrackDynamics& dynamics, const std::string& path)
    : dynamics_(&dynamics), out_(path) {
  FERRO_THROW_UNLESS(out_.good(), fmt::format("cannot write '{}'", path));
  columns_ = {"t", "step", "iterations", "solves"};
  for (const auto& l : dynamics.moving_loads().loads())
    for (const char* c : {"_s", "_uz", "_uy"}) columns_.push_back(l.name + c);
  for (const auto& p : dynamics.spec().output_points)
    for (const char* c : {"_uz", "_uy", "_vz", "_slope_z"}) columns_.push_back(p.name + c);
  for (const auto& s : dynamics.spec().output_sleepers) {
    sleepers_.emplace_back(dynamics.model(), s.s);
    for (const char* c : {"_pad_right_fz", "_pad_left_fz", "_foundation_fz"}) columns_.push_back(s.name + c);
  }
  for (size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
  out_ << "\n";
}

void DynamicHistoryWriter::Write(const track::StepReport& report) {
  const track::DynamicState& st = dynamics_->state();
  const track::TrackModel& model = dynamics_->model();
  std::string row = fmt::format("{:.7g},{},{},{}", st.t, st.step, report.iterations, report.solves);
  const auto& loads = dynamics_->moving_loads();
  for (size_t i = 0; i < loads.loads().size(); ++i) {
    const double s = loads.Position(i, st.t);
    if (loads.OnTrack(i, st.t)) {
      const Vec6 w = track::SampleRailAt(model, loads.loads()[i].rail, s, st.u);
      row += fmt::format(",{:.7g},{:.9g},{:.9g}", s, w[2], w[1]);
    } else {
      row += fmt::format(",{:.7g},nan,nan", s);
    }
  }
  for (const auto& p : dynamics_->spec().output_points) {
    const track::RailPoint rp = model.LocateOnRail(p.rail, p.s);
    const Vec6 w = model.SampleRail(rp, st.u);
    const Vec6 v = model.SampleRail(rp, st.u_dot);
    row += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g}", w[2], w[1], v[2], -w[4]);
  }
  for (const auto& probe : sleepers_) {
    const track::SleeperForces f = probe.Calc(st.u, st.u_dot);
    row += fmt::format(",{:.9g},{:.9g},{:.9g}", f.pad_right_W.z(), f.pad_left_W.z(), f.foundation_W.z());
  }
  out_ << row << "\n";
  if (++rows_ % 200 == 0) out_.flush();
}

VtkSeriesWriter::VtkSeriesWriter(const track::TrackModel& model, const std::string& dir, double deformation_scale)
    : model_(&model), dir_(dir), scale_(deformation_scale) {
  fs::create_directories(fs::path(dir) / "vtk");
}

namespace {
/* The file of frame i of a track VTK series, relative to its folder. */
std::string TrackVtkName(size_t i) { return fmt::format("vtk/track_{:06d}.vtk", i); }
}  // namespace

void VtkSeriesWriter::Write(double t, const VecX& u) {
  const std::string name = TrackVtkName(times_.size());
  WriteTrackVtk(*model_, u, scale_, (fs::path(dir_) / name).string());
  times_.push_back(t);
  files_.push_back(name);
  // Rewrite the collection so that it is valid at any moment of the run.
  const std::string pvd = (fs::path(dir_) / "track.pvd").string();
  std::ofstream out(pvd + ".tmp");
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (size_t i = 0; i < times_.size(); ++i)
    out << fmt::format("    <DataSet timestep=\"{:.7g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", times_[i], files_[i]);
  out << "  </Collection>\n</VTKFile>\n";
  out.close();
  fs::rename(pvd + ".tmp", pvd);
}

void VtkSeriesWriter::ContinueAfter(std::vector<double> times) {
  times_ = std::move(times);
  files_.clear();
  for (size_t i = 0; i < times_.size(); ++i) files_.push_back(TrackVtkName(i));
}

void WriteModesCsv(const track::TrackModel& model, const track::ModalResult& modes, const std::string& path) {
  std::ofstream out(path);
  FERRO_THROW_UNLESS(out.good(), fmt::format("cannot write '{}'", path));
  out << "mode,frequency_hz,label,rail_vertical,rail_lateral,sleeper_vertical\n";
  for (int i = 0; i < modes.frequencies_hz.size(); ++i) {
    const track::ModeCharacter c = track::ClassifyMode(model, modes.shapes.col(i));
    out << fmt::format("{},{:.6g},{},{:.4f},{:.4f},{:.4f}\n", i + 1, modes.frequencies_hz[i], c.label, c.rail_vertical,
                       c.rail_lateral, c.sleeper_vertical);
  }
}

void WriteReceptance(const track::ReceptanceResult& r, const std::string& dir) {
  {
    std::ofstream out((fs::path(dir) / "receptance.csv").string());
    FERRO_THROW_UNLESS(out.good(), "cannot write receptance.csv");
    out << "f_hz";
    for (const auto& c : r.curves) out << "," << c.name << "_abs," << c.name << "_phase_deg";
    out << "\n";
    for (size_t k = 0; k < r.frequencies_hz.size(); ++k) {
      out << fmt::format("{:.6g}", r.frequencies_hz[k]);
      for (const auto& c : r.curves) out << fmt::format(",{:.6e},{:.3f}", c.magnitude[k], c.phase_deg[k]);
      out << "\n";
    }
  }
  {
    std::ofstream out((fs::path(dir) / "resonances.csv").string());
    out << "curve,f_hz,magnitude_m_per_N,feature\n";
    for (const auto& res : r.resonances)
      out << fmt::format("{},{:.6g},{:.6e},{}\n", res.curve, res.frequency_hz, res.magnitude, res.feature);
  }
  {
    std::ofstream out((fs::path(dir) / "receptance.json").string());
    out << fmt::format(
        "{{\n  \"sleeper_s\": {},\n  \"mid_span_s\": {},\n  \"pinned_pinned_hz\": {:.6g},\n"
        "  \"pinned_pinned_lateral_hz\": {:.6g},\n  \"clamped_to_pinned\": {}\n}}\n",
        r.sleeper_s, r.mid_span_s, r.pinned_pinned_hz, r.pinned_pinned_lateral_hz,
        track::ReceptanceResult::kClampedToPinned);
  }
}

}  // namespace ferro::results
