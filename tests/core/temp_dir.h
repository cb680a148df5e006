#pragma once
// The tests of tests/core that write files: a directory of the test's own.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "core/parallel.h"

namespace parallax::core_testing {

namespace fs = std::filesystem;

// A fresh directory, the same on every rank, removed at the end (kept when PARALLAX_KEEP_TEST_DIRS
// is set, to look at the files).
class TempDir {
 public:
  TempDir() {
    long id = is_root() ? static_cast<long>(::getpid()) : 0;
    MPI_Bcast(&id, 1, MPI_LONG, 0, world());
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            fmt::format("parallax_{}_{}_{}", test->test_suite_name(), test->name(), id);
    if (is_root()) {
      fs::remove_all(path_);
      fs::create_directories(path_);
    }
    MPI_Barrier(world());
  }
  ~TempDir() {
    MPI_Barrier(world());
    if (is_root() && !std::getenv("PARALLAX_KEEP_TEST_DIRS")) fs::remove_all(path_);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace parallax::core_testing
