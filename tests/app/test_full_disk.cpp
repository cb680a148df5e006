// A run whose disk fills up, or whose directory is read-only, stops with exit code 2 and a message
// naming the file, and what it computed before stays usable: the last complete checkpoint opens and
// a restart from it (moved to a disk with room) ends ok (issue 25). A real full disk: a small
// tmpfs, which root may mount (CI runs as root); where mounting is not allowed the test is skipped
// and says why.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/checkpoint.h"
#include "core/summary.h"
#include "tests/app/shell.h"

namespace parallax {
namespace {

using app_testing::parallax;
using app_testing::Result;
using app_testing::scene;

class SmallDisk : public testing::Test {
 protected:
  void SetUp() override {
    mount_ = std::filesystem::temp_directory_path() / "parallax_small_disk";
    umount2(mount_.c_str(), MNT_DETACH);
    std::filesystem::remove_all(mount_);
    std::filesystem::create_directories(mount_);
    if (mount("tmpfs", mount_.c_str(), "tmpfs", 0, "size=2400k") != 0) {
      GTEST_SKIP() << "cannot mount a tmpfs at " << mount_ << " (" << std::strerror(errno)
                   << "): the full-disk test needs root";
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) umount2(mount_.c_str(), MNT_DETACH);
    std::filesystem::remove_all(mount_);
  }
  std::filesystem::path mount_;
  bool mounted_ = false;
};

TEST_F(SmallDisk, AFullDiskStopsTheRunAndKeepsTheLastCheckpoint) {
  // 64^2 cells: a checkpoint of 0.38 MB (and its temporary beside it while written), fields of
  // 0.24 MB every 0.1 s: 2.4 MB fill up near t = 0.6 s, after several checkpoints past t = 0.
  const auto dir = mount_ / "run";
  const Result r = parallax(
      "run " + scene("taylor-green-2d") + " --solver eulerian --level 1 -q --out " + dir.string() +
      " --set time.end=4 --set output.interval=0.1 --set output.checkpoint_interval=0.1");
  ASSERT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(dir.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Segmentation"), std::string::npos) << r.output;
  // The message is one line (HDF5's description of a failed write spans two).
  const std::size_t at = r.output.find("No space left on device");
  EXPECT_EQ(r.output.rfind('\n', at), r.output.rfind('\n', r.output.find("error: "))) << r.output;

  // The last complete checkpoint: readable, and a restart from it on a disk with room ends ok at
  // the end time, as the uninterrupted run does.
  ASSERT_TRUE(std::filesystem::exists(dir / "checkpoint.h5"));
  double t_checkpoint = -1.0;
  {
    const Checkpoint c = Checkpoint::open(dir / "checkpoint.h5");
    t_checkpoint = c.number("run/time");
  }
  EXPECT_GT(t_checkpoint, 0.0);
  EXPECT_LT(t_checkpoint, 4.0);
  const auto moved = std::filesystem::temp_directory_path() / "parallax_full_disk_moved";
  std::filesystem::remove_all(moved);
  std::filesystem::copy(dir, moved, std::filesystem::copy_options::recursive);
  const Result again = parallax("run --restart " + moved.string() + " -q --no-fields");
  ASSERT_EQ(again.code, 0) << again.output;
  const Summary s = read_summary(moved / "summary.json");
  EXPECT_EQ(s.status, "ok");
  EXPECT_NEAR(s.time, 4.0, 1e-12);
  std::filesystem::remove_all(moved);
}

TEST_F(SmallDisk, AReadOnlyDirectoryIsRefusedNamingIt) {
  ASSERT_EQ(mount("tmpfs", mount_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=2400k"), 0)
      << std::strerror(errno);
  const auto dir = mount_ / "run";
  const Result r =
      parallax("run " + scene("taylor-green-2d") + " --solver exact -q --out " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(dir.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Read-only file system"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace parallax
