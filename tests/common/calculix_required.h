#pragma once
// Skips a CalculiX test when ccx is not installed, except in CI (CI=true), where the setup
// script installs it: there a missing ccx is a broken build and the test fails.

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "calculix/calculix_deck.h"

#define FERRO_REQUIRE_CALCULIX()                                                   \
  do {                                                                             \
    if (!::ferro::calculix::IsCalculixAvailable()) {                               \
      const char* ci = std::getenv("CI");                                          \
      if (ci != nullptr && std::string(ci) == "true") {                            \
        FAIL() << "ccx (CalculiX) is not installed; scripts/setup.sh installs it"; \
      }                                                                            \
      GTEST_SKIP() << "ccx (CalculiX) is not installed (bash scripts/setup.sh)";   \
    }                                                                              \
  } while (0)
