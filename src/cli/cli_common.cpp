// Helpers shared by the commands of `ferro`: diagnostics reporting and loading a track model.

#include <iostream>
#include <string>

#include "cli/commands.h"
#include "common/error.h"

namespace ferro::cli {

void ReportDiagnostics(Diagnostics* diagnostics) {
  std::string errors;
  for (const auto& d : diagnostics->TakeUnreported()) {
    if (d.severity == Diagnostic::Severity::kWarning) {
      std::cerr << d.Format() << '\n';
    } else {
      errors += d.Format() + "\n";
    }
  }
  if (!errors.empty()) throw InputError(errors);
}

analyses::LoadedTrack LoadTrack(const std::string& path, const std::vector<std::string>& sets) {
  Diagnostics diagnostics;
  const std::vector<schema::Override> overrides = schema::ParseOverrideArguments(sets, &diagnostics);
  std::unique_ptr<const analyses::LoadedTrack> loaded;
  if (!diagnostics.has_errors())
    loaded = analyses::LoadTrackFile(analyses::ModelSource::File(path), overrides, &diagnostics);
  ReportDiagnostics(&diagnostics);
  return *loaded;
}

}  // namespace ferro::cli
