// Fuzz target: the track model file (io/track_model_file.h) read from memory through its
// schema, geometry generation and measured-record reading included.
#include "fuzz/fuzz_input.h"
#include "io/track_model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ferro::fuzz::AsText(data, size);
  ferro::fuzz::ReadExpectingOnlyInputErrors([&](ferro::Diagnostics* diagnostics) {
    ferro::io::ParseTrackModel(text, "fuzz-track.yaml", ferro::fuzz::kBaseDir, {}, diagnostics);
  });
  return 0;
}
