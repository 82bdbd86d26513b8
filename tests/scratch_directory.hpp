// A directory of this test process's own for the files its tests write (several checkouts and
// parallel ctest jobs run the tests on one machine): under the system's temporary directory,
// named after the process, and removed when the process ends if every test in it passed (a
// failed test's files are kept, to look at).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace repose::test {

inline const std::filesystem::path& scratch_directory() {
  struct Scratch {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("repose_tests_" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(path); }
    ~Scratch() {
      if (!::testing::UnitTest::GetInstance()->Passed()) return;
      std::error_code ignored;  // nothing to report at exit
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Scratch scratch;
  return scratch.path;
}

}  // namespace repose::test
