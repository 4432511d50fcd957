#pragma once
/// @file The flexible-track model file (YAML, long tables in CSV): one declared schema
/// (DeclareTrackModel, schema/schema.h) from which the reader, the `--set` overrides, the resolved
/// echo and the key reference of docs/model-format.md all come. The spec it fills is
/// track::TrackSpec (src/track/track_spec.h).
///
/// Every problem goes to a Diagnostics object as
///   <file>:<line>:<col>: error: <key.path>: <what>; expected <x>, got <y>[; hint: <h>]
/// and parsing goes on after a problem, so that one run lists all of them (docs/style.md §5).
/// Every spec element gets the SourceLocation of its key (rail geometry samples: the CSV line),
/// so that the track preprocessor's semantic errors still cite the user's input.

#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "schema/override.h"
#include "schema/schema.h"
#include "track/track_spec.h"

namespace ferro::io {

/// The track model file as read: the spec, plus the file's own forms of what the spec holds in
/// another shape (the parameters of a generated straight track, the rail tables), and where
/// each key was written.
struct TrackFileSpec {
  track::TrackSpec spec{};
  schema::SourceMap sources{};
  /// `geometry.straight` (track::MakeStraightTrackGeometry's parameters), if that form is used.
  struct Straight {
    double length{0.0};          ///< m
    double rail_distance{0.0};   ///< m
    double height{0.0};          ///< m
    double sample_spacing{0.0};  ///< m (0: the two ends only)
  };
  bool has_straight{false};
  Straight straight{};
  /// `geometry.rails`: per rail, the rows [s, X, Y, Z, tx, ty, tz, nx, ny, nz, bx, by, bz] and
  /// the CSV file they came from ("" if inline).
  struct RailTable {
    std::vector<std::vector<double>> rows{};
    std::vector<SourceLocation> row_where{};
    std::string file{};
  };
  bool has_rails{false};
  RailTable right{}, left{};
  /// The track length (the last s of the rails) once the geometry was read without error.
  std::optional<double> geometry_length{};
};

/// The track model file's schema: every key, its type, unit, range, default and meaning
/// (schema/schema.h). Files it names are resolved against `*base_dir`; problems found while the
/// geometry is generated or the measured records are read go to `diagnostics` (null when the
/// archive does not read).
void DeclareTrackModel(schema::Archive* a, TrackFileSpec* file, const std::string* base_dir, Diagnostics* diagnostics);

/// Reads, parses and validates the model file at `path`; relative CSV paths are resolved
/// against the file's folder. Every problem is reported to `diagnostics`.
/// @returns the spec, meaningful only if !diagnostics->has_errors().
track::TrackSpec LoadTrackModel(const std::string& path, const std::vector<schema::Override>& overrides,
                                Diagnostics* diagnostics);

/// Same as LoadTrackModel, from a string: `virtual_path` names the text in messages and
/// relative CSV paths are resolved against `base_dir` (the current directory if empty).
track::TrackSpec ParseTrackModel(const std::string& yaml_text, const std::string& virtual_path,
                                 const std::string& base_dir, const std::vector<schema::Override>& overrides,
                                 Diagnostics* diagnostics);

/// The fully resolved model, defaults included, as YAML text (for `ferro check` and the echo at
/// the top of outputs), written by the schema's echo. Parsing the text gives back the same spec
/// (source locations aside): numbers are written with the shortest text that reads back
/// exactly; pads and foundations in the six-key form {x, y, z, rx, ry, rz}; the rail geometry
/// as `alignment:` (the design data, defaults included) if it was generated from one, as
/// `straight:` if it is exactly what that generator makes (MakeStraightTrackGeometry), else per
/// rail as the absolute path of the CSV file it was read from (RailGeometrySpec::where.file with
/// line 0), else inline as rows of 13 numbers; measured irregularity files as absolute paths.
std::string FormatResolvedTrackModel(const track::TrackSpec& spec);

}  // namespace ferro::io
