#include "core/io/h5.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "core/parallel.h"

namespace parallax {
namespace {

// Owns one HDF5 identifier; the close function depends on the kind of object.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  Handle& operator=(Handle&&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// The innermost message of HDF5's error stack (where the failure started), then clears it; we print
// nothing ourselves and let the exception carry it.
std::string hdf5_reason() {
  std::string reason;
  auto take_first = [](unsigned, const H5E_error2_t* err, void* data) -> herr_t {
    auto* out = static_cast<std::string*>(data);
    if (out->empty() && err->desc) *out = err->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_first, &reason);
  H5Eclear2(H5E_DEFAULT);
  // One line: the file driver's description of a failed write spans two ("time = ...\n, ...").
  std::replace(reason.begin(), reason.end(), '\n', ' ');
  return reason;
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& name,
                       const std::string& what) {
  const std::string reason = hdf5_reason();
  std::string message = file.string() + ": " + what;
  if (!name.empty()) message += " '" + name + "'";
  if (!reason.empty()) message += " (" + reason + ")";
  throw std::runtime_error(message);
}

void check(herr_t status, const std::filesystem::path& file, const std::string& name,
           const char* what) {
  if (status < 0) fail(file, name, what);
}

// Dimensions of a structured array, slowest first: (k, j, i) in 3D, (j, i) in 2D, plus components.
std::vector<hsize_t> structured(const std::array<long, 3>& n, bool three_d, hsize_t components_axis,
                                int components) {
  std::vector<hsize_t> d;
  if (three_d) d.push_back(static_cast<hsize_t>(n[2]));
  d.push_back(static_cast<hsize_t>(n[1]));
  d.push_back(static_cast<hsize_t>(n[0]));
  if (components > 1) d.push_back(components_axis);
  return d;
}

Handle simple_space(const std::vector<hsize_t>& dims) {
  return Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
}

// Selects `count` values from `start` in `file_space`, or nothing; returns the matching memory
// space.
Handle select(hid_t file_space, const std::vector<hsize_t>& start,
              const std::vector<hsize_t>& count, hsize_t n) {
  Handle memory = simple_space({n > 0 ? n : 1});
  if (n == 0) {
    H5Sselect_none(file_space);
    H5Sselect_none(memory.get());
  } else {
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  }
  return memory;
}

void check_block(const std::filesystem::path& file, const std::string& name, const Block& b,
                 std::size_t values, int components) {
  bool ok = components >= 1 && values == b.local_size() * static_cast<std::size_t>(components);
  for (int a = 0; a < 3; ++a)
    ok = ok && b.start[a] >= 0 && b.count[a] >= 0 && b.start[a] + b.count[a] <= b.global[a];
  if (!ok)
    throw std::invalid_argument(file.string() + ": block does not match data of '" + name + "'");
}

}  // namespace

H5File::H5File(const std::filesystem::path& path, Mode mode, hsize_t user_block)
    : path_(path), parallel_(ranks() > 1) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr noise
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (parallel_) H5Pset_fapl_mpio(fapl.get(), world(), MPI_INFO_NULL);
  if (mode == Mode::create) {
    Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    if (user_block > 0) check(H5Pset_userblock(fcpl.get(), user_block), path_, "", "user block");
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
    if (file_ < 0) fail(path_, "", "cannot create HDF5 file");
  } else {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
    if (file_ < 0) fail(path_, "", "cannot open HDF5 file");
  }
}

H5File::~H5File() {
  if (file_ >= 0) H5Fclose(file_);
}

H5File::H5File(H5File&& other) noexcept
    : file_(std::exchange(other.file_, -1)),
      path_(std::move(other.path_)),
      parallel_(other.parallel_) {}

H5File& H5File::operator=(H5File&& other) noexcept {
  if (this != &other) {
    if (file_ >= 0) H5Fclose(file_);
    file_ = std::exchange(other.file_, -1);
    path_ = std::move(other.path_);
    parallel_ = other.parallel_;
  }
  return *this;
}

namespace {

Handle transfer(bool parallel) {
  Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  if (parallel) H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
  return dxpl;
}

Handle create_dataset(hid_t file, const std::filesystem::path& path, const std::string& name,
                      hid_t type, hid_t space) {
  if (file < 0) fail(path, name, "file is closed, cannot write");
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle set(H5Dcreate2(file, name.c_str(), type, space, lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
  if (!set.ok()) fail(path, name, "cannot create dataset");
  return set;
}

Handle open_dataset(hid_t file, const std::filesystem::path& path, const std::string& name) {
  if (file < 0) fail(path, name, "file is closed, cannot read");
  Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) fail(path, name, "no dataset");
  return set;
}

// Small data every rank holds identically: rank 0 writes it, the others take part selecting
// nothing.
void write_small(hid_t file, bool parallel, const std::filesystem::path& path,
                 const std::string& name, hid_t file_type, hid_t memory_type, hid_t space,
                 hsize_t n, const void* data) {
  Handle set = create_dataset(file, path, name, file_type, space);
  if (n == 0) return;
  Handle memory(H5Scopy(space), H5Sclose);
  Handle file_space(H5Scopy(space), H5Sclose);
  if (rank() != 0) {
    H5Sselect_none(memory.get());
    H5Sselect_none(file_space.get());
  }
  Handle dxpl = transfer(parallel);
  check(H5Dwrite(set.get(), memory_type, memory.get(), file_space.get(), dxpl.get(), data), path,
        name, "cannot write dataset");
}

template <class T>
std::vector<T> read_all(hid_t file, bool parallel, const std::filesystem::path& path,
                        const std::string& name, hid_t type) {
  Handle set = open_dataset(file, path, name);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) fail(path, name, "cannot read dataset");
  std::vector<T> values(static_cast<std::size_t>(n));
  if (n == 0) return values;
  Handle dxpl = transfer(parallel);
  check(H5Dread(set.get(), type, H5S_ALL, H5S_ALL, dxpl.get(), values.data()), path, name,
        "cannot read dataset");
  return values;
}

}  // namespace

void H5File::write(const std::string& name, std::span<const double> local, const Block& block,
                   int components) {
  check_block(path_, name, block, local.size(), components);
  const bool three_d = block.global[2] > 1;
  Handle space = simple_space(structured(block.global, three_d, components, components));
  Handle set = create_dataset(file_, path_, name, H5T_IEEE_F64LE, space.get());
  Handle memory = select(space.get(), structured(block.start, three_d, 0, components),
                         structured(block.count, three_d, components, components), local.size());
  Handle dxpl = transfer(parallel_);
  check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), dxpl.get(), local.data()),
        path_, name, "cannot write dataset");
}

void H5File::read(const std::string& name, std::span<double> local, const Block& block,
                  int components) const {
  check_block(path_, name, block, local.size(), components);
  const bool three_d = block.global[2] > 1;
  if (shape(name) != structured(block.global, three_d, components, components))
    fail(path_, name, "block does not match the shape of dataset");
  Handle set = open_dataset(file_, path_, name);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  Handle memory = select(space.get(), structured(block.start, three_d, 0, components),
                         structured(block.count, three_d, components, components), local.size());
  Handle dxpl = transfer(parallel_);
  check(H5Dread(set.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), dxpl.get(), local.data()),
        path_, name, "cannot read dataset");
}

void H5File::write_whole(const std::string& name, std::span<const double> values) {
  Handle space = simple_space({values.size()});
  write_small(file_, parallel_, path_, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(),
              values.size(), values.data());
}

void H5File::write_whole(const std::string& name, std::span<const long> values) {
  Handle space = simple_space({values.size()});
  // A fixed file type, so that files read the same on every platform; HDF5 converts.
  write_small(file_, parallel_, path_, name, H5T_STD_I64LE, H5T_NATIVE_LONG, space.get(),
              values.size(), values.data());
}

std::vector<double> H5File::read_whole(const std::string& name) const {
  return read_all<double>(file_, parallel_, path_, name, H5T_NATIVE_DOUBLE);
}

std::vector<long> H5File::read_whole_integers(const std::string& name) const {
  return read_all<long>(file_, parallel_, path_, name, H5T_NATIVE_LONG);
}

long H5File::write_concatenated(const std::string& name, std::span<const double> local,
                                int components) {
  if (components < 1 || local.size() % static_cast<std::size_t>(components) != 0)
    throw std::invalid_argument(path_.string() + ": '" + name + "' is not a whole number of items");
  const long n = static_cast<long>(local.size()) / components;
  long offset = 0;
  if (parallel_) MPI_Exscan(&n, &offset, 1, MPI_LONG, MPI_SUM, world());
  if (rank() == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  const long total = sum_all(n);
  std::vector<hsize_t> dims{static_cast<hsize_t>(total)};
  std::vector<hsize_t> start{static_cast<hsize_t>(offset)}, count{static_cast<hsize_t>(n)};
  if (components > 1) {
    dims.push_back(components);
    start.push_back(0);
    count.push_back(components);
  }
  Handle space = simple_space(dims);
  Handle set = create_dataset(file_, path_, name, H5T_IEEE_F64LE, space.get());
  if (total == 0) return offset;
  Handle memory = select(space.get(), start, count, local.size());
  Handle dxpl = transfer(parallel_);
  check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), dxpl.get(), local.data()),
        path_, name, "cannot write dataset");
  return offset;
}

void H5File::write_scalar(const std::string& name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  write_small(file_, parallel_, path_, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), 1,
              &value);
}

void H5File::write_scalar(const std::string& name, long value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  write_small(file_, parallel_, path_, name, H5T_STD_I64LE, H5T_NATIVE_LONG, space.get(), 1,
              &value);
}

// Fixed-length strings of exactly the text's size (parallel HDF5 cannot write variable-length
// data); NULLPAD keeps every byte, and an empty text is a dataset with a null dataspace.
void H5File::write_text(const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(value.empty() ? H5S_NULL : H5S_SCALAR), H5Sclose);
  write_small(file_, parallel_, path_, name, type.get(), type.get(), space.get(),
              value.empty() ? 0 : 1, value.data());
}

double H5File::read_scalar(const std::string& name) const {
  const std::vector<double> v = read_whole(name);
  if (v.size() != 1) fail(path_, name, "not a scalar");
  return v[0];
}

long H5File::read_integer(const std::string& name) const {
  const std::vector<long> v = read_whole_integers(name);
  if (v.size() != 1) fail(path_, name, "not a scalar");
  return v[0];
}

std::string H5File::read_text(const std::string& name) const {
  Handle set = open_dataset(file_, path_, name);
  Handle type(H5Dget_type(set.get()), H5Tclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  if (H5Tget_class(type.get()) != H5T_STRING) fail(path_, name, "not a text dataset");
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) return {};
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(path_, name, "not a single text");
  Handle dxpl = transfer(parallel_);
  if (H5Tis_variable_str(type.get()) > 0) {  // written by other tools
    Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), H5T_VARIABLE);
    char* text = nullptr;
    check(H5Dread(set.get(), memory.get(), H5S_ALL, H5S_ALL, dxpl.get(), &text), path_, name,
          "cannot read text");
    std::string value = text ? text : "";
    H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, &text);
    return value;
  }
  std::string value(H5Tget_size(type.get()), '\0');
  check(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, dxpl.get(), value.data()), path_, name,
        "cannot read text");
  const std::size_t end = value.find('\0');
  if (H5Tget_strpad(type.get()) != H5T_STR_NULLPAD && end != std::string::npos) value.resize(end);
  return value;
}

bool H5File::has(const std::string& name) const {
  if (file_ < 0) return false;
  // H5Lexists fails rather than answering when a group on the way is missing: walk the path.
  std::string prefix;
  std::size_t begin = 0;
  while (begin <= name.size()) {
    std::size_t end = name.find('/', begin);
    if (end == std::string::npos) end = name.size();
    if (end > begin) {
      prefix.push_back('/');
      prefix.append(name, begin, end - begin);
      if (H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    begin = end + 1;
  }
  return !prefix.empty();
}

std::vector<hsize_t> H5File::shape(const std::string& name) const {
  Handle set = open_dataset(file_, path_, name);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(path_, name, "cannot read the shape of");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

std::vector<std::string> H5File::names(const std::string& group) const {
  if (file_ < 0) fail(path_, group, "file is closed, cannot list");
  Handle g(H5Gopen2(file_, group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(path_, group, "no group");
  std::vector<std::string> out;
  auto collect = [](hid_t, const char* link, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(link);
    return 0;
  };
  hsize_t index = 0;
  check(H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collect, &out), path_, group,
        "cannot list group");
  return out;
}

void H5File::flush() {
  if (file_ >= 0) check(H5Fflush(file_, H5F_SCOPE_GLOBAL), path_, "", "cannot flush");
}

void H5File::close() {
  if (file_ < 0) return;
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  check(status, path_, "", "cannot close");
}

}  // namespace parallax
