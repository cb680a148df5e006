#pragma once
// A thin RAII layer over the HDF5 C API (the OpenMPI build of HDF5, the one PETSc links).
// Files opened with more than one MPI rank use MPI-IO; every call below is then collective, and
// distributed arrays are written and read as hyperslabs (Block). Scalars, strings and whole arrays
// are written by every rank with the same value (HDF5 keeps one).
#include <hdf5.h>

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/io/block.h"

namespace parallax {

class H5File {
 public:
  enum class Mode { create, read };
  // Throws std::runtime_error naming the file when HDF5 cannot open or create it. A created file
  // may reserve a user block of `user_block` bytes at its start (a power of two, at least 512),
  // which HDF5 leaves to the caller: Checkpoint writes its header there.
  H5File(const std::filesystem::path& path, Mode mode, hsize_t user_block = 0);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&& other) noexcept;

  // Dataset names may contain '/': the groups on the way are created.
  // A distributed structured array: dataset shape (global[2], global[1], global[0]) minus trailing
  // unit axes kept as given (shape is 3D when global[2] > 1, else 2D), times `components` as the
  // last axis when components > 1. Each rank passes its Block and its local values (i fastest,
  // components interleaved).
  void write(const std::string& name, std::span<const double> local, const Block& block,
             int components = 1);
  void read(const std::string& name, std::span<double> local, const Block& block,
            int components = 1) const;
  // A 1D array, written by all ranks with identical contents (axis nodes, small tables).
  void write_whole(const std::string& name, std::span<const double> values);
  void write_whole(const std::string& name, std::span<const long> values);
  std::vector<double> read_whole(const std::string& name) const;
  std::vector<long> read_whole_integers(const std::string& name) const;
  // A 1D array distributed by rank in order: rank r writes its `local` after those of ranks < r.
  // Returns the global offset of this rank's first value (in units of `components`).
  long write_concatenated(const std::string& name, std::span<const double> local,
                          int components = 1);
  void write_scalar(const std::string& name, double value);
  void write_scalar(const std::string& name, long value);
  void write_text(const std::string& name, const std::string& value);
  double read_scalar(const std::string& name) const;
  long read_integer(const std::string& name) const;
  std::string read_text(const std::string& name) const;
  bool has(const std::string& name) const;
  std::vector<hsize_t> shape(const std::string& name) const;
  // The names of the links (datasets and groups) directly under a group, sorted; read_grid uses it
  // to find the fields of a grid.
  std::vector<std::string> names(const std::string& group = "/") const;

  void flush();
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  hid_t file_ = -1;
  std::filesystem::path path_;
  bool parallel_ = false;
};

}  // namespace parallax
