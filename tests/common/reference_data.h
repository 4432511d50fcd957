#pragma once
// Reference files the tests compare against. The copies in tests/data/reference are
// sufficient: they are part of the repository, with their origin and licence in
// tests/data/reference/README.md (the Kalker table, and the profiles of data/profiles/). A
// folder ../shared/reference beside the checkout, where a workplace keeps the same files, is
// read first if present; it is optional and adds nothing to the copies. A missing file skips a
// test on a developer's machine but fails it in CI (CI=true), where it would mean the
// comparison silently stopped running.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace ferro::test {

/* The optional ../shared/reference beside the checkout if present, else (normally) the
   repository's copies in tests/data/reference. */
inline std::string ReferenceDir() {
  const std::string shared = std::string(FERRO_SOURCE_DIR) + "/../shared/reference";
  if (std::filesystem::exists(shared + "/kalker_creep_coefficients.csv")) return shared;
  return std::string(FERRO_SOURCE_DIR) + "/tests/data/reference";
}

}  // namespace ferro::test

#define FERRO_REQUIRE_REFERENCE_FILE(ok, what)                                        \
  do {                                                                                \
    if (!(ok)) {                                                                      \
      const char* ci = std::getenv("CI");                                             \
      if (ci != nullptr && std::string(ci) == "true") FAIL() << "missing " << (what); \
      GTEST_SKIP() << "missing " << (what);                                           \
    }                                                                                 \
  } while (0)
