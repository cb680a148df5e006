#include "core/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "core/io/h5.h"
#include "core/parallel.h"

namespace parallax {
namespace {

// Marks a file as ours, so that open() can tell a checkpoint from any other HDF5 file. Format 2
// added the header below.
constexpr const char* format_key = "parallax_checkpoint_format";
constexpr long format_version = 2;

// The header: HDF5 leaves the file's first `header_size` bytes (its user block) to us. Written
// once every rank has closed the file, it holds the file's length and a CRC-32 of everything after
// it, as text:
//   PARALLAX CHECKPOINT\nbytes <length>\ncrc32 <8 hex digits>\n
// and zeros to the end of the block. open() checks both before HDF5 sees the file: libhdf5 is not
// safe on damaged input (it leaks on a corrupted object header: tests/core/
// test_fuzz_regressions.cpp), so a truncated or corrupted file is refused with a message saying
// so, and HDF5 only ever reads bytes it wrote itself.
constexpr std::size_t header_size = 512;
constexpr std::string_view magic = "PARALLAX CHECKPOINT\n";

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32): the table for one byte at a time.
constexpr std::array<std::uint32_t, 256> crc_table = [] {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}();

// The CRC-32 of a file's bytes from `header_size` to its end.
std::uint32_t contents_crc(std::ifstream& in) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(header_size));
  std::uint32_t crc = 0xFFFFFFFFu;
  std::vector<char> chunk(1 << 20);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    for (std::size_t i = 0; i < n; ++i)
      crc = crc_table[(crc ^ static_cast<unsigned char>(chunk[i])) & 0xFFu] ^ (crc >> 8);
  }
  return crc ^ 0xFFFFFFFFu;
}

// Writes the header into a closed checkpoint file (rank 0).
void seal(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read to seal");
  const std::uint32_t crc = contents_crc(in);
  in.close();
  const auto length = std::filesystem::file_size(file);
  std::array<char, header_size> header{};
  std::snprintf(header.data(), header.size(), "%.*sbytes %ju\ncrc32 %08x\n",
                static_cast<int>(magic.size()), magic.data(), static_cast<std::uintmax_t>(length),
                static_cast<unsigned>(crc));
  std::fstream out(file, std::ios::binary | std::ios::in | std::ios::out);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": cannot write the checkpoint header");
}

// Reads one "<key> <number>\n" line of the header; false when it is not one.
bool header_field(std::string_view& rest, std::string_view key, int base, std::uintmax_t& value) {
  if (rest.substr(0, key.size()) != key || rest.size() <= key.size() || rest[key.size()] != ' ')
    return false;
  rest.remove_prefix(key.size() + 1);
  const std::size_t end = rest.find('\n');
  if (end == 0 || end == std::string_view::npos || end > 20) return false;
  value = 0;
  for (char c : rest.substr(0, end)) {
    const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : base;
    if (digit >= base || value > (UINTMAX_MAX - digit) / base) return false;
    value = value * base + digit;
  }
  rest.remove_prefix(end + 1);
  return true;
}

// What is wrong with a file given as a checkpoint ("" when nothing is): the checks open() makes
// before HDF5 reads a byte of it.
std::string verify(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return "not a Parallax checkpoint (no such file)";
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) return "not a Parallax checkpoint (cannot read it)";
  std::array<char, header_size> block{};
  in.read(block.data(), static_cast<std::streamsize>(block.size()));
  const std::string_view header(block.data(), static_cast<std::size_t>(in.gcount()));
  if (header.substr(0, magic.size()) != magic)
    return "not a Parallax checkpoint (no checkpoint header: another program's file, or one from "
           "a build before checkpoint format " +
           std::to_string(format_version) + ")";
  if (header.size() < header_size)
    return "truncated checkpoint (" + std::to_string(header.size()) + " bytes: less than its " +
           std::to_string(header_size) + "-byte header)";
  std::string_view rest = header.substr(magic.size());
  std::uintmax_t length = 0, crc = 0;
  if (!header_field(rest, "bytes", 10, length) || !header_field(rest, "crc32", 16, crc) ||
      length < header_size || crc > 0xFFFFFFFFu)
    return "corrupted checkpoint (its header is damaged)";
  if (size < length)
    return "truncated checkpoint (" + std::to_string(size) + " of " + std::to_string(length) +
           " bytes: a copy or a disk that was cut short)";
  if (size > length)
    return "corrupted checkpoint (" + std::to_string(size) + " bytes, its header says " +
           std::to_string(length) + ")";
  const std::uint32_t actual = contents_crc(in);
  if (actual != crc) {
    char numbers[64];
    std::snprintf(numbers, sizeof numbers, "CRC-32 %08x, its header says %08x",
                  static_cast<unsigned>(actual), static_cast<unsigned>(crc));
    return "corrupted checkpoint (the contents have changed since it was written: " +
           std::string(numbers) + ")";
  }
  return {};
}

std::filesystem::path temporary(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  return tmp;
}

// Pushes a file (or a directory's entry list) to the disk, so that the rename below never makes a
// checkpoint visible whose data are still only in the page cache.
void sync_to_disk(const std::filesystem::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) {
    if (directory) return;  // some filesystems refuse to open directories: best effort
    throw std::runtime_error(path.string() + ": cannot open to sync");
  }
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0 && !directory) throw std::runtime_error(path.string() + ": cannot sync");
}

}  // namespace

Checkpoint::Checkpoint(std::unique_ptr<H5File> file, std::filesystem::path path, bool writing)
    : file_(std::move(file)), path_(std::move(path)), writing_(writing) {}
Checkpoint::~Checkpoint() = default;
Checkpoint::Checkpoint(Checkpoint&&) noexcept = default;
Checkpoint& Checkpoint::operator=(Checkpoint&&) noexcept = default;

Checkpoint Checkpoint::create(const std::filesystem::path& path) {
  on_root([&] {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  });
  // A stale .tmp from an interrupted write is simply truncated.
  auto file = std::make_unique<H5File>(temporary(path), H5File::Mode::create, header_size);
  file->write_scalar(format_key, format_version);
  return Checkpoint(std::move(file), path, true);
}

Checkpoint Checkpoint::open(const std::filesystem::path& path) {
  // Rank 0 reads the file through once; every rank gets its verdict (open is collective).
  std::string wrong = is_root() ? verify(path) : std::string();
  int length = static_cast<int>(wrong.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, world());
  wrong.resize(static_cast<std::size_t>(length));
  MPI_Bcast(wrong.data(), length, MPI_CHAR, 0, world());
  if (!wrong.empty()) throw InputError(path.string() + ": " + wrong);
  const auto not_one = [&](const std::string& why) {
    return InputError(path.string() + ": not a Parallax checkpoint (" + why + ")");
  };
  std::unique_ptr<H5File> file;
  try {
    file = std::make_unique<H5File>(path, H5File::Mode::read);
  } catch (const std::runtime_error&) {
    throw not_one("not a readable HDF5 file");
  }
  if (!file->has(format_key)) throw not_one("no " + std::string(format_key));
  const long version = file->read_integer(format_key);
  if (version != format_version)
    throw not_one("format " + std::to_string(version) + ", this build reads " +
                  std::to_string(format_version));
  return Checkpoint(std::move(file), path, false);
}

namespace {

H5File& writable(const std::unique_ptr<H5File>& file, bool writing, const std::string& name) {
  if (!file || !writing)
    throw std::logic_error("checkpoint: cannot write '" + name + "' (not open for writing)");
  return *file;
}

const H5File& readable(const std::unique_ptr<H5File>& file, const std::string& name) {
  if (!file) throw std::logic_error("checkpoint: cannot read '" + name + "' (closed)");
  return *file;
}

}  // namespace

void Checkpoint::write(const std::string& name, double value) {
  writable(file_, writing_, name).write_scalar(name, value);
}

void Checkpoint::write(const std::string& name, long value) {
  writable(file_, writing_, name).write_scalar(name, value);
}

void Checkpoint::write(const std::string& name, const std::string& value) {
  writable(file_, writing_, name).write_text(name, value);
}

void Checkpoint::write(const std::string& name, std::span<const double> values) {
  writable(file_, writing_, name).write_whole(name, values);
}

void Checkpoint::write(const std::string& name, std::span<const double> local, const Block& block,
                       int components) {
  writable(file_, writing_, name).write(name, local, block, components);
}

double Checkpoint::number(const std::string& name) const {
  return readable(file_, name).read_scalar(name);
}

long Checkpoint::integer(const std::string& name) const {
  return readable(file_, name).read_integer(name);
}

std::string Checkpoint::text(const std::string& name) const {
  return readable(file_, name).read_text(name);
}

std::vector<double> Checkpoint::array(const std::string& name) const {
  return readable(file_, name).read_whole(name);
}

void Checkpoint::read(const std::string& name, std::span<double> local, const Block& block,
                      int components) const {
  readable(file_, name).read(name, local, block, components);
}

bool Checkpoint::has(const std::string& name) const {
  return file_ && file_->has(name);
}

void Checkpoint::commit(const std::function<void()>& before_rename) {
  H5File& file = writable(file_, writing_, "(commit)");
  file.flush();
  file.close();
  file_.reset();
  writing_ = false;
  const std::filesystem::path tmp = temporary(path_);
  MPI_Barrier(world());  // every rank's part is in the file before rank 0 reads it to seal it
  on_root([&] { seal(tmp); });
  if (before_rename) before_rename();
  on_root([&] {
    sync_to_disk(tmp, false);
    std::filesystem::rename(tmp, path_);  // atomic: readers see the old checkpoint or the new one
    sync_to_disk(path_.has_parent_path() ? path_.parent_path() : ".", true);
  });
  MPI_Barrier(world());  // on_root already waits for rank 0; this keeps the contract explicit
}

}  // namespace parallax
