#pragma once
/// @file Result writers of the static track analysis: DIR/summary.json, DIR/nodes.csv and the
/// VTK files that ParaView opens (legacy ASCII unstructured grids, beams as line cells).

#include <string>

#include "track/static_analysis.h"
#include "track/track_model.h"

namespace ferro::results {

/// nodes.csv: one row per node: id, role, s, x, y, z, ux, uy, uz, rx, ry, rz (SI; W frame).
/// @throws ferro::Error if the file cannot be written.
void WriteNodesCsv(const track::TrackModel& model, const VecX& u, const std::string& path);

/// summary.json: model size, the largest downward displacement of each rail and of the
/// sleepers, the six displacements at each loaded point (with gravity included: also the same
/// for the loads alone, under "loads_only"), the residual and the phase timings.
/// `resolved_config` is the resolved model (YAML text) echoed into the file.
void WriteStaticSummaryJson(const track::TrackModel& model, const track::StaticSolution& solution,
                            const std::string& resolved_config, const std::string& path);

/// A VTK file of the mesh: beams and pads as lines, fields displacement, rotation, role and
/// element group. With deformation_scale > 0 the points are moved by scale·u (the deformed
/// mesh); with 0 they are the undeformed positions.
void WriteTrackVtk(const track::TrackModel& model, const VecX& u, double deformation_scale, const std::string& path);

}  // namespace ferro::results
