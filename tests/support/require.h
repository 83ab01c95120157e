#pragma once
// For a test that needs what the suite cannot make itself (a Debian package's data, the
// shared data folder, a library CMake may leave out): skip where it is missing, but fail
// under CI (the CI variable, which .ci/run sets), where scripts/install-deps provides all of
// it, so that a missing dependency never turns a red suite green.
#include <cstdlib>

#include <gtest/gtest.h>

#define CS_SKIP_OR_FAIL_IN_CI(why)                                         \
  do {                                                                     \
    if (std::getenv("CI")) FAIL() << why << " (CI must have it: run scripts/install-deps)"; \
    GTEST_SKIP() << why;                                                   \
  } while (0)
