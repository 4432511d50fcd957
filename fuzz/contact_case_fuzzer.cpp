// Fuzz target: the contact case file (io/contact_case_file.h) read from memory; the profile
// files it names are loaded and validated too.
#include "fuzz/fuzz_input.h"
#include "io/contact_case_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ferro::fuzz::AsText(data, size);
  ferro::fuzz::ReadExpectingOnlyInputErrors([&](ferro::Diagnostics* diagnostics) {
    ferro::io::ParseContactCase(text, "fuzz-contact.yaml", ferro::fuzz::kBaseDir, {}, diagnostics);
  });
  return 0;
}
