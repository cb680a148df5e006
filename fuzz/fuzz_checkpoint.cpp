// libFuzzer target: the checkpoint reader (core/checkpoint.h). The input is a file's bytes: a
// truncated, corrupted or foreign file. It is opened as `parallax run --restart` opens one, then
// every dataset in it is read the ways the solvers' load() read theirs (number, integer, text,
// array, and a block read with the dataset's own shape), plus the run's own entries by name.
// Expected answers: an InputError from open (not a checkpoint), a std::runtime_error naming the
// file from a read (a dataset missing or of another kind). Anything else is a finding.
#include <mpi.h>
#include <sanitizer/lsan_interface.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/io/h5.h"

namespace {

using parallax::Block;
using parallax::Checkpoint;
using parallax::H5File;

template <class F>
void attempt(F&& read) {
  try {
    read();
  } catch (const std::runtime_error&) {
    // a read the file cannot answer: the error names the file and the dataset
  }
}

// A block read as a solver's load() does, with the block the dataset's shape implies: a 2D grid
// (j, i), a 2D grid of vectors (j, i, c) or a 3D grid (k, j, i).
void read_blocks(const Checkpoint& c, const H5File& file, const std::string& name) {
  std::vector<hsize_t> shape;
  attempt([&] { shape = file.shape(name); });
  if (shape.size() < 2 || shape.size() > 4) return;
  std::size_t total = 1;
  for (hsize_t n : shape) total *= n;
  if (total == 0 || total > (1u << 20)) return;  // the fuzzer's own buffer, not the reader's
  const auto n = [&](std::size_t axis) { return static_cast<long>(shape[axis]); };
  std::vector<std::pair<Block, int>> blocks;
  if (shape.size() == 2) blocks.push_back({Block::whole({n(1), n(0), 1}), 1});
  if (shape.size() == 3) {
    blocks.push_back({Block::whole({n(1), n(0), 1}), static_cast<int>(n(2))});
    blocks.push_back({Block::whole({n(2), n(1), n(0)}), 1});
  }
  if (shape.size() == 4)
    blocks.push_back({Block::whole({n(2), n(1), n(0)}), static_cast<int>(n(3))});
  for (const auto& b : blocks) {
    std::vector<double> local(b.first.local_size() * static_cast<std::size_t>(b.second));
    attempt([&] { c.read(name, local, b.first, b.second); });
  }
}

void read_everything(const Checkpoint& c, const H5File& file, const std::string& group,
                     int& budget) {
  std::vector<std::string> names;
  attempt([&] { names = file.names(group); });
  for (const std::string& link : names) {
    if (--budget < 0) return;
    const std::string name = group == "/" ? link : group + "/" + link;
    if (!c.has(name)) continue;
    attempt([&] { c.number(name); });
    attempt([&] { c.integer(name); });
    attempt([&] { c.text(name); });
    attempt([&] { c.array(name); });
    read_blocks(c, file, name);
    read_everything(c, file, name, budget);  // a group: its members
  }
}

void read_checkpoint(const std::string& path) {
  const Checkpoint c = Checkpoint::open(path);
  // What read_restart_info and restore_loop read (core/run.cpp).
  for (const char* name : {"run/scene_text", "run/scene_file", "run/solver"})
    attempt([&] { c.text(name); });
  for (const char* name :
       {"run/level", "run/step", "run/output_taken", "run/checkpoint_taken", "run/monitor_taken"})
    attempt([&] { c.integer(name); });
  for (const char* name : {"run/time", "run/wall_seconds"}) attempt([&] { c.number(name); });
  // The file is whole and ours: walk it (a second handle on it, for the shapes and names).
  std::unique_ptr<H5File> file;
  attempt([&] { file = std::make_unique<H5File>(path, H5File::Mode::read); });
  int budget = 256;
  if (file) read_everything(c, *file, "/", budget);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  // The reader is the parallel one; on one rank it reads plainly. What OpenMPI (PMIx, hwloc)
  // allocates at start-up and keeps is not a leak of the reader's.
  __lsan_disable();
  MPI_Init(argc, argv);
  __lsan_enable();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/fuzz_checkpoint." + std::to_string(::getpid()) + ".h5";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    read_checkpoint(path);
  } catch (const parallax::InputError&) {
    // not a checkpoint (the expected answer to most inputs)
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_checkpoint: %s escaped the reader: %s\n", typeid(e).name(),
                 e.what());
    std::abort();
  }
  return 0;
}
