/// \file scratch_dir.h
/// \brief A test's own empty folder under the system's temporary one.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace spacecurve::test {

/// \brief `<temp>/spacecurve_<what>_<process id>_<test name>`, emptied and created. The process id keeps
/// two suites run at once on one machine (a CI clone beside a working tree) out of each other's files.
inline std::filesystem::path scratchDir(const std::string& what) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("spacecurve_" + what + "_" + std::to_string(::getpid()) + "_" +
                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace spacecurve::test
