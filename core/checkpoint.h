#pragma once
// Checkpoints: everything a run needs to continue as if it had not stopped. Written atomically: the
// data go to `checkpoint.h5.tmp`, which is renamed over `checkpoint.h5` only once complete, so an
// interrupted write leaves the previous checkpoint intact and readable. A header before the HDF5
// data (its user block) holds the file's length and a CRC-32 of its contents; open() checks them
// before HDF5 reads the file, so a truncated or corrupted checkpoint is an InputError saying so.
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/io/block.h"

namespace parallax {

class H5File;

class Checkpoint {
 public:
  // Opens `<path>.tmp` for writing; commit() renames it to `path`.
  static Checkpoint create(const std::filesystem::path& path);
  // Opens an existing checkpoint for reading (collective); InputError naming the file when it is
  // not one, or is truncated or corrupted.
  static Checkpoint open(const std::filesystem::path& path);
  ~Checkpoint();
  Checkpoint(Checkpoint&&) noexcept;
  Checkpoint& operator=(Checkpoint&&) noexcept;

  void write(const std::string& name, double value);
  void write(const std::string& name, long value);
  void write(const std::string& name, const std::string& value);
  // Arrays identical on every rank (or a serial run's arrays).
  void write(const std::string& name, std::span<const double> values);
  // A distributed structured array: this rank's block.
  void write(const std::string& name, std::span<const double> local, const Block& block,
             int components = 1);

  double number(const std::string& name) const;
  long integer(const std::string& name) const;
  std::string text(const std::string& name) const;
  std::vector<double> array(const std::string& name) const;
  void read(const std::string& name, std::span<double> local, const Block& block,
            int components = 1) const;
  bool has(const std::string& name) const;

  // Flushes, closes and renames the temporary file over the final one (collective).
  // `before_rename` runs between the two; the tests use it to simulate a crash there.
  void commit(const std::function<void()>& before_rename = {});
  const std::filesystem::path& path() const { return path_; }

 private:
  Checkpoint(std::unique_ptr<H5File> file, std::filesystem::path path, bool writing);
  std::unique_ptr<H5File> file_;
  std::filesystem::path path_;
  bool writing_ = false;
};

}  // namespace parallax
