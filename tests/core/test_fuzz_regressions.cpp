// What fuzz_checkpoint found (scripts/fuzz.sh, issue 25), kept as tests. libhdf5 leaks, and is not
// safe, on a damaged file: a corrupted object header made H5Dopen2 leak 2.7 kB per dataset
// (tests/data/fuzz/checkpoint-format1-hdf5-leak.h5, the fuzzer's input, a mutated format-1
// checkpoint). Checkpoint::open now checks the header's length and CRC-32 first, so HDF5 never
// reads a truncated or corrupted checkpoint; under scripts/sanitize.sh these tests would also
// show any leak again.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/io/h5.h"
#include "core/parallel.h"
#include "tests/core/temp_dir.h"

namespace parallax {
namespace {

namespace fs = std::filesystem;

using core_testing::TempDir;

std::vector<char> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::vector<char>& bytes, std::size_t n) {
  if (is_root())
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(n));
  MPI_Barrier(world());
}

fs::path small_checkpoint(const fs::path& dir) {
  const fs::path path = dir / "checkpoint.h5";
  Checkpoint c = Checkpoint::create(path);
  c.write("run/time", 0.25);
  c.write("run/step", 7L);
  c.write("run/scene_text", std::string("name: cavity\n"));
  const std::vector<double> values(64, 1.5);
  c.write("solver/values", std::span<const double>(values));
  c.commit();
  return path;
}

// The InputError's message, which names the file; "" when open succeeded.
std::string refusal(const fs::path& path) {
  try {
    Checkpoint::open(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path.string() + ": ", 0), 0u) << what;
    return what.substr(path.string().size() + 2);
  }
  return "";
}

bool starts(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

TEST(FuzzRegressions, CorruptedFormatOneFileNeverReachesHdf5) {
  const fs::path file = fs::path(PARALLAX_TEST_DATA) / "fuzz" / "checkpoint-format1-hdf5-leak.h5";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_TRUE(starts(refusal(file), "not a Parallax checkpoint (no checkpoint header"))
      << refusal(file);
}

TEST(FuzzRegressions, TruncatedCheckpointIsRefusedAsTruncated) {
  TempDir dir;
  const fs::path path = small_checkpoint(dir.path());
  const std::vector<char> whole = bytes_of(path);
  ASSERT_GT(whole.size(), 1024u);
  const fs::path cut = dir.path() / "cut.h5";
  for (std::size_t n : {whole.size() - 1, whole.size() / 2, std::size_t{600}}) {
    write_bytes(cut, whole, n);
    const std::string why = refusal(cut);
    EXPECT_EQ(why,
              fmt::format("truncated checkpoint ({} of {} bytes: a copy or a disk that was cut "
                          "short)",
                          n, whole.size()));
  }
  write_bytes(cut, whole, 24);  // inside the header
  EXPECT_EQ(refusal(cut), "truncated checkpoint (24 bytes: less than its 512-byte header)");
  write_bytes(cut, whole, 0);
  EXPECT_TRUE(starts(refusal(cut), "not a Parallax checkpoint (no checkpoint header"))
      << refusal(cut);
}

TEST(FuzzRegressions, EveryChangedByteIsRefusedAsCorrupted) {
  TempDir dir;
  const fs::path path = small_checkpoint(dir.path());
  const std::vector<char> whole = bytes_of(path);
  const fs::path bad = dir.path() / "bad.h5";
  int refused = 0, tried = 0;
  // Past the header, every 97th byte in turn (a prime stride: offsets in every HDF5 structure).
  for (std::size_t at = 512; at < whole.size(); at += 97) {
    std::vector<char> changed = whole;
    changed[at] = static_cast<char>(changed[at] ^ 0x5a);
    write_bytes(bad, changed, changed.size());
    ++tried;
    const std::string why = refusal(bad);
    refused += starts(why,
                      "corrupted checkpoint (the contents have changed since it was written: "
                      "CRC-32 ");
  }
  EXPECT_GT(tried, 20);
  EXPECT_EQ(refused, tried);
  // A byte added at the end, and a damaged header.
  std::vector<char> longer = whole;
  longer.push_back('\0');
  write_bytes(bad, longer, longer.size());
  EXPECT_EQ(refusal(bad), fmt::format("corrupted checkpoint ({} bytes, its header says {})",
                                      longer.size(), whole.size()));
  std::vector<char> header = whole;
  header[26] = 'x';  // a digit of "bytes <length>"
  write_bytes(bad, header, header.size());
  EXPECT_EQ(refusal(bad), "corrupted checkpoint (its header is damaged)");
  // The intact file still opens and reads back.
  EXPECT_EQ(refusal(path), "");
  EXPECT_DOUBLE_EQ(Checkpoint::open(path).number("run/time"), 0.25);
}

TEST(FuzzRegressions, ForeignHdf5FileIsNotACheckpoint) {
  TempDir dir;
  const fs::path other = dir.path() / "fields.h5";
  {
    H5File f(other, H5File::Mode::create);
    f.write_scalar("parallax_checkpoint_format", 2L);  // even one that claims the format
  }
  MPI_Barrier(world());
  EXPECT_TRUE(starts(refusal(other), "not a Parallax checkpoint (no checkpoint header"))
      << refusal(other);
}

}  // namespace
}  // namespace parallax
