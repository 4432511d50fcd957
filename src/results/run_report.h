#pragma once
/// @file The per-run HTML report of `ferro report DIR`: one self-contained page (no file beside it
/// is needed to view it) for a `ferro run` output folder — per track model the run's outcome, the
/// hunting verdicts, the EN 14363 running-safety, track-loading and ride values with their limits,
/// the track loads under the wheels
/// and pass/fail, the EN 12299 comfort at the floor points, the notes (short records), the PNG
/// plots of DIR embedded as data URIs, and the resolved run file (the model echo).
///
/// Reads DIR/<flexible|rigid>/summary.json (at least one), DIR/resolved-run.yaml (optional) and
/// DIR/*.png (optional, in name order). Element ids for scripts and tests: `run-<track>`,
/// `en14363-wheels-<track>`, `en14363-axles-<track>`, `en14363-stability-<track>`, `en14363-accelerations-<track>`,
/// `en12299-<track>`, `hunting-<track>`, `track-loading-<track>`, `plots`, `model-echo`; each pass/fail cell has the
/// class `pass` or `fail`.

#include <string>

namespace ferro::results {

/// What WriteRunReport wrote.
struct RunReportInfo {
  std::string path{};    ///< DIR/report.html.
  int tracks{0};         ///< track models reported.
  int images{0};         ///< PNGs embedded.
  int failed_checks{0};  ///< pass/fail cells that are "fail".
};

/// Writes DIR/report.html.
/// @throws ferro::InputError if DIR has no <flexible|rigid>/summary.json, or a summary is not
///         valid JSON (naming the file, line and column); ferro::Error if the page cannot be written.
RunReportInfo WriteRunReport(const std::string& dir);

/// `text` with &, <, >, " and ' replaced by their HTML entities.
std::string EscapeHtml(const std::string& text);

/// The base64 encoding (RFC 4648, with padding) of `bytes`.
std::string Base64(const std::string& bytes);

}  // namespace ferro::results
