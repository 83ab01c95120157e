#pragma once
// For a test that needs what the suite cannot make itself (a Debian package's data, which
// scripts/install-deps installs; the motorbike case in ../shared/data beside the checkout;
// a library CMake may leave out): skip where it is missing, but fail under CI (CI=true,
// which .ci/run sets and where all of it is present), so that a missing dependency never
// turns a red suite green.
#include <cstdlib>
#include <filesystem>
#include <cstring>

#include <gtest/gtest.h>

#define CS_SKIP_OR_FAIL_IN_CI(why)                                         \
  do {                                                                     \
    if (const char* ci = std::getenv("CI"); ci && std::strcmp(ci, "true") == 0)             \
      FAIL() << why << " (CI must have it: scripts/install-deps, ../shared/data)";          \
    GTEST_SKIP() << why;                                                   \
  } while (0)

// Skips (fails under CI) unless `path` exists, naming the Debian package that installs it.
#define CS_REQUIRE_PATH(path, package)                                                       \
  do {                                                                                     \
    if (!std::filesystem::exists(path)) CS_SKIP_OR_FAIL_IN_CI((path) << " missing (apt-get install " package ")"); \
  } while (0)
