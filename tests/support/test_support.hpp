// SPDX-License-Identifier: Apache-2.0
#pragma once
// Helpers for every test suite: the message of an expected ssr::Error, and a fresh scratch folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include "ssr/core/error.hpp"

namespace ssr::test_support {

/// The message of the ssr::Error that `f` throws; "" when it throws none (other exceptions pass).
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// Paths removed when the test process ends, if every test in it passed (a failure keeps them to
/// look at), so that test runs do not pile up in the system temp folder.
inline void remove_at_exit(const std::filesystem::path& path) {
  struct Paths {
    std::vector<std::filesystem::path> paths;
    ~Paths() {
      if (!::testing::UnitTest::GetInstance()->Passed()) return;
      std::error_code ignored;
      for (const auto& p : paths) std::filesystem::remove_all(p, ignored);
    }
  };
  static Paths paths;
  paths.paths.push_back(path);
}

/// <system temp>/ssr_<name>_<pid>, absent (removed if it exists); removed again at exit.
inline std::filesystem::path absent_scratch_path(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ssr_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  remove_at_exit(dir);
  return dir;
}

/// An empty folder <system temp>/ssr_<name>_<pid>, emptied if it exists; removed again at exit.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = absent_scratch_path(name);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ssr::test_support
