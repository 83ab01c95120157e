#pragma once
// A fresh directory under the build's test-output folder, named after the running test.
#include <filesystem>

#include <gtest/gtest.h>

namespace cs::test {

inline std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::path(CS_TEST_OUTPUT_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace cs::test
