// Fuzz target: the measured track-irregularity record (io/irregularity_file.h). The reader
// takes a path, so the input goes through a scratch file.
#include "fuzz/fuzz_input.h"
#include "io/irregularity_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ferro::fuzz::WriteScratchFile(ferro::fuzz::AsText(data, size), ".csv");
  ferro::fuzz::ReadExpectingOnlyInputErrors([&](ferro::Diagnostics* diagnostics) {
    ferro::track::MeasuredIrregularitySpec spec;
    ferro::io::ReadMeasuredIrregularity(path, {"fuzz-track.yaml", 1, 1}, &spec, diagnostics);
  });
  return 0;
}
