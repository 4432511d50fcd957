// Fuzz target: the profile readers (contact/profile_reader.h) in every format, then the
// validation and the spline a valid point set is interpolated with.
//
// Input: byte 0 chooses the options (bits 0-1 the format: csv, en15302, simpack; bit 2 rail or
// wheel; bit 3 mirror_y; bit 4 a smoothing length); the rest is the file's text.
#include "contact/profile.h"
#include "contact/profile_reader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  using ferro::contact::ProfileFormat;
  constexpr ProfileFormat kFormats[] = {ProfileFormat::kCsv, ProfileFormat::kEn15302, ProfileFormat::kSimpack,
                                        ProfileFormat::kAuto};
  constexpr const char* kNames[] = {"fuzz.csv", "fuzz.dat", "fuzz.prw", "fuzz.prr"};
  const uint8_t choice = data[0];
  ferro::contact::ProfileReadOptions options;
  options.format = kFormats[choice & 3];
  options.kind = (choice & 4) ? ferro::contact::ProfileKind::kRail : ferro::contact::ProfileKind::kWheel;
  options.mirror_y = (choice & 8) != 0;
  ferro::contact::ProfileOptions spline;
  spline.smoothing_length = (choice & 16) ? 2e-3 : 0.0;
  const std::string text = ferro::fuzz::AsText(data + 1, size - 1);
  ferro::fuzz::ReadExpectingOnlyInputErrors([&](ferro::Diagnostics* diagnostics) {
    const auto points = ferro::contact::ParseProfileText(text, kNames[choice & 3], options, diagnostics);
    if (!points || !ferro::contact::ValidateProfilePoints(*points, diagnostics)) return;
    const auto profile = ferro::contact::Profile::Build(*points, spline);
    // Evaluate where the contact search does: across the whole parameter range.
    for (int i = 0; i <= 8; ++i) (void)profile.ConvexCurvature(profile.length() * i / 8.0);
    (void)profile.FirstCrossingOfHeight(profile.z_top() - 14e-3);
  });
  return 0;
}
