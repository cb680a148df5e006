#include "core/output.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/io/h5.h"
#include "core/io/text_file.h"
#include "core/parallel.h"

namespace parallax {
namespace {

constexpr const char* axis_names[3] = {"x", "y", "z"};

// What the index needs about one grid of one output, enough to write its XDMF without the h5 file.
struct GridInfo {
  struct Field {
    std::string name;
    std::string center;  // "Cell" or "Node", as XDMF spells it
    int components = 1;
    std::vector<hsize_t> dims;  // dataset shape, slowest first
  };
  GridInfo() = default;
  GridInfo(std::string name, std::string kind, int dim)
      : name(std::move(name)), kind(std::move(kind)), dim(dim) {}
  std::string name, kind;
  int dim = 2;
  std::array<long, 3> nodes{1, 1, 1};
  std::vector<Field> fields;
};

struct EntryInfo {
  std::string file;  // relative to the run directory
  double time = 0.0;
  long step = 0;
  std::vector<std::shared_ptr<const GridInfo>> grids;
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GridInfo::Field, name, center, components, dims)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GridInfo, name, kind, dim, nodes, fields)

std::vector<hsize_t> structured_dims(const std::array<long, 3>& n, int components) {
  std::vector<hsize_t> d;
  if (n[2] > 1) d.push_back(static_cast<hsize_t>(n[2]));
  d.push_back(static_cast<hsize_t>(n[1]));
  d.push_back(static_cast<hsize_t>(n[0]));
  if (components > 1) d.push_back(static_cast<hsize_t>(components));
  return d;
}

// Node blocks hold one node more than cell blocks on the last rank of each axis.
Block node_block(const Block& cells, int dim) {
  Block b = cells;
  for (int a = 0; a < dim; ++a) {
    b.global[a] = cells.global[a] + 1;
    if (cells.local_size() > 0 && cells.start[a] + cells.count[a] == cells.global[a]) ++b.count[a];
  }
  return b;
}

Block cell_block(const Block& nodes, int dim) {
  Block b = nodes;
  for (int a = 0; a < dim; ++a) {
    b.global[a] = nodes.global[a] - 1;
    if (nodes.count[a] > 0 && nodes.start[a] + nodes.count[a] == nodes.global[a]) --b.count[a];
  }
  return b;
}

void check_field_name(const std::string& grid, const std::string& field) {
  if (field.empty() || field.find('/') != std::string::npos || field == "x" || field == "y" ||
      field == "z" || field == "xyz")
    throw std::invalid_argument("grid '" + grid + "': '" + field + "' cannot name a field");
}

}  // namespace

struct Output::GridEntry : GridInfo {
  using GridInfo::GridInfo;
};
struct FieldSeries::Entry : EntryInfo {};

Output::Output(std::unique_ptr<H5File> file, std::string h5_name, double time, long step)
    : file_(std::move(file)), h5_name_(std::move(h5_name)), time_(time), step_(step) {}
Output::~Output() = default;
Output::Output(Output&&) noexcept = default;
Output& Output::operator=(Output&&) noexcept = default;

namespace {

void write_field(H5File& file, GridInfo& grid, const FieldView& f, const Block& block) {
  check_field_name(grid.name, f.name);
  file.write(grid.name + "/" + f.name, f.data, block, f.components);
  grid.fields.push_back({f.name, f.centering == Centering::cell ? "Cell" : "Node", f.components,
                         structured_dims(block.global, f.components)});
}

H5File& open_file(const std::unique_ptr<H5File>& file) {
  if (!file) throw std::logic_error("Output: already committed");
  return *file;
}

}  // namespace

void Output::cartesian(const std::string& grid_name, const CartesianGrid& grid, const Block& cells,
                       std::span<const FieldView> fields) {
  H5File& file = open_file(file_);
  auto entry = std::make_shared<GridEntry>(grid_name, "cartesian", grid.dim());
  for (int a = 0; a < 3; ++a) {
    const long n = a < grid.dim() ? grid.cells(a) : 1;
    if (cells.global[a] != n)
      throw std::invalid_argument(
          fmt::format("grid '{}': block has {} cells along axis {}, grid {}", grid_name,
                      cells.global[a], a, n));
    entry->nodes[a] = a < grid.dim() ? n + 1 : 1;
  }
  for (int a = 0; a < grid.dim(); ++a)
    file.write_whole(grid_name + "/" + axis_names[a], std::span<const double>(grid.faces(a)));
  const Block nodes = node_block(cells, grid.dim());
  for (const FieldView& f : fields)
    write_field(file, *entry, f, f.centering == Centering::cell ? cells : nodes);
  grids_.push_back(std::move(entry));
}

void Output::curvilinear(const std::string& grid_name, const Block& nodes,
                         std::span<const double> xyz, std::span<const FieldView> fields) {
  H5File& file = open_file(file_);
  auto entry = std::make_shared<GridEntry>(grid_name, "curvilinear", nodes.global[2] > 1 ? 3 : 2);
  entry->nodes = nodes.global;
  file.write(grid_name + "/xyz", xyz, nodes, 3);
  const Block cells = cell_block(nodes, entry->dim);
  for (const FieldView& f : fields)
    write_field(file, *entry, f, f.centering == Centering::cell ? cells : nodes);
  grids_.push_back(std::move(entry));
}

void Output::particles(const std::string& grid_name, std::span<const double> xyz,
                       std::span<const FieldView> fields) {
  H5File& file = open_file(file_);
  auto entry = std::make_shared<GridEntry>(grid_name, "particles", 3);
  const long local = static_cast<long>(xyz.size() / 3);
  file.write_concatenated(grid_name + "/xyz", xyz, 3);
  const long total = sum_all(local);
  entry->nodes = {total, 1, 1};
  for (const FieldView& f : fields) {
    check_field_name(grid_name, f.name);
    if (f.data.size() != static_cast<std::size_t>(local * f.components))
      throw std::invalid_argument(
          fmt::format("grid '{}': field '{}' has {} values for {} particles", grid_name, f.name,
                      f.data.size(), local));
    file.write_concatenated(grid_name + "/" + f.name, f.data, f.components);
    std::vector<hsize_t> dims{static_cast<hsize_t>(total)};
    if (f.components > 1) dims.push_back(static_cast<hsize_t>(f.components));
    // One value per particle: the vertices are the cells too, Node is what ParaView glyphs use.
    entry->fields.push_back({f.name, "Node", f.components, dims});
  }
  grids_.push_back(std::move(entry));
}

namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    const char* entity = c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : nullptr;
    if (c == '"') entity = "&quot;";
    if (entity)
      out += entity;
    else
      out += c;
  }
  return out;
}

std::string data_item(const std::vector<hsize_t>& dims, const std::string& file,
                      const std::string& path, const std::string& pad) {
  return fmt::format(
      "{}<DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/{}"
      "</DataItem>\n",
      pad, fmt::join(dims, " "), xml_escape(file), xml_escape(path));
}

std::string attribute_type(int components) {
  return components == 1   ? "Scalar"
         : components == 3 ? "Vector"
         : components == 6 ? "Tensor6"
         : components == 9 ? "Tensor"
                           : "Matrix";
}

void append_mesh(std::string& x, const GridInfo& g, const std::string& file,
                 const std::string& pad) {
  const std::string in = pad + "  ";
  const std::vector<hsize_t> nodes = structured_dims(g.nodes, 1);
  if (g.kind == "cartesian") {
    x += fmt::format("{}<Topology TopologyType=\"{}DRectMesh\" Dimensions=\"{}\"/>\n", pad, g.dim,
                     fmt::join(nodes, " "));
    x += fmt::format("{}<Geometry GeometryType=\"{}\">\n", pad, g.dim == 3 ? "VXVYVZ" : "VXVY");
    for (int a = 0; a < g.dim; ++a)
      x += data_item({static_cast<hsize_t>(g.nodes[a])}, file, g.name + "/" + axis_names[a], in);
  } else if (g.kind == "curvilinear") {
    x += fmt::format("{}<Topology TopologyType=\"{}DSMesh\" Dimensions=\"{}\"/>\n", pad, g.dim,
                     fmt::join(nodes, " "));
    x += pad + "<Geometry GeometryType=\"XYZ\">\n";
    x += data_item(structured_dims(g.nodes, 3), file, g.name + "/xyz", in);
  } else {
    x += fmt::format(
        "{}<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n",
        pad, g.nodes[0]);
    x += pad + "<Geometry GeometryType=\"XYZ\">\n";
    x += data_item({static_cast<hsize_t>(g.nodes[0]), 3}, file, g.name + "/xyz", in);
  }
  x += pad + "</Geometry>\n";
}

void append_grid(std::string& x, const GridInfo& g, const EntryInfo& e, const std::string& pad) {
  const std::string in = pad + "  ";
  x += fmt::format("{}<Grid Name=\"{}\" GridType=\"Uniform\">\n", pad, xml_escape(g.name));
  x += fmt::format("{}<Time Value=\"{}\"/>\n", in, e.time);
  append_mesh(x, g, e.file, in);
  for (const auto& f : g.fields) {
    x += fmt::format("{}<Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"{}\">\n", in,
                     xml_escape(f.name), attribute_type(f.components), f.center);
    x += data_item(f.dims, e.file, g.name + "/" + f.name, in + "  ");
    x += in + "</Attribute>\n";
  }
  x += pad + "</Grid>\n";
}

// One time step: the grid itself, or a spatial collection when the output holds several.
void append_step(std::string& x, const EntryInfo& e) {
  const std::string pad(6, ' ');
  if (e.grids.size() == 1) return append_grid(x, *e.grids.front(), e, pad);
  x += fmt::format("{}<Grid Name=\"step {}\" GridType=\"Collection\" CollectionType=\"Spatial\">\n",
                   pad, e.step);
  x += fmt::format("{}  <Time Value=\"{}\"/>\n", pad, e.time);
  for (const auto& g : e.grids) append_grid(x, *g, e, pad + "  ");
  x += pad + "</Grid>\n";
}

nlohmann::json entry_json(const EntryInfo& e) {
  nlohmann::json grids = nlohmann::json::array();
  for (const auto& g : e.grids) grids.push_back(*g);
  return {{"file", e.file}, {"time", e.time}, {"step", e.step}, {"grids", grids}};
}

std::vector<EntryInfo> read_index(const std::filesystem::path& index) {
  std::vector<EntryInfo> entries;
  std::ifstream in(index);
  if (!in) return entries;  // a run that never wrote fields
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& item : j.at("entries")) {
      EntryInfo e;
      e.file = item.at("file").get<std::string>();
      e.time = item.at("time").get<double>();
      e.step = item.at("step").get<long>();
      for (const auto& g : item.at("grids"))
        e.grids.push_back(std::make_shared<GridInfo>(g.get<GridInfo>()));
      entries.push_back(std::move(e));
    }
  } catch (const nlohmann::json::exception& err) {
    throw std::runtime_error(index.string() + ": not a field index (" + err.what() + ")");
  }
  return entries;
}

}  // namespace

FieldSeries::FieldSeries(std::filesystem::path run_dir, bool resume, double resume_time)
    : dir_(std::move(run_dir)), xdmf_(dir_ / "fields.xdmf") {
  on_root([&] { std::filesystem::create_directories(dir_ / "fields"); });
  if (!resume) {
    // A fresh run in a directory that holds an earlier attempt's outputs (one killed before its
    // first checkpoint, started again): that attempt's index is emptied before the files it lists
    // are overwritten, so that fields.xdmf never lists a file being rewritten.
    on_root([&] {
      if (std::filesystem::exists(dir_ / "fields" / "index.json") || std::filesystem::exists(xdmf_))
        write_index();
    });
    return;
  }
  const double limit = resume_time + 1e-9 * std::max(1.0, std::abs(resume_time));
  std::vector<std::string> dropped;
  for (EntryInfo& e : read_index(dir_ / "fields" / "index.json")) {
    if (e.time <= limit) {
      auto entry = std::make_shared<Entry>();
      static_cast<EntryInfo&>(*entry) = std::move(e);
      entries_.push_back(std::move(entry));
    } else {
      dropped.push_back(e.file);
    }
  }
  // The outputs after the restart time belong to the abandoned part of the run: the index forgets
  // them at once, and their files go so that the new ones numbered after the kept ones replace
  // them (the index first: it never lists a removed file).
  on_root([&] {
    write_index();
    for (const auto& file : dropped) std::filesystem::remove(dir_ / file);
  });
}

FieldSeries::~FieldSeries() = default;

Output FieldSeries::begin(double time, long step) {
  long ordinal = 0;
  if (!entries_.empty()) {
    const std::string& last = entries_.back()->file;  // "fields/NNNNNN.h5"
    ordinal = std::stol(std::filesystem::path(last).stem().string()) + 1;
  }
  std::string name = fmt::format("fields/{:06d}.h5", ordinal);
  auto file = std::make_unique<H5File>(dir_ / name, H5File::Mode::create);
  file->write_scalar("time", time);
  file->write_scalar("step", step);
  return Output(std::move(file), std::move(name), time, step);
}

void FieldSeries::commit(Output& out) {
  if (!out.file_) throw std::logic_error("FieldSeries: output already committed");
  out.file_->close();
  out.file_.reset();
  auto entry = std::make_shared<Entry>();
  entry->file = out.h5_name_;
  entry->time = out.time_;
  entry->step = out.step_;
  entry->grids.assign(out.grids_.begin(), out.grids_.end());
  entries_.push_back(std::move(entry));
  on_root([&] { write_index(); });
}

std::size_t FieldSeries::size() const {
  return entries_.size();
}

// Rank 0 only. The JSON sidecar is what a resumed run reads; the XDMF is what ParaView reads.
void FieldSeries::write_index() const {
  nlohmann::json list = nlohmann::json::array();
  std::string x =
      "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <Domain>\n"
      "    <Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries_) {
    list.push_back(entry_json(*e));
    append_step(x, *e);
  }
  x += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  const nlohmann::json index{{"format", "parallax fields"}, {"version", 1}, {"entries", list}};
  write_atomically(dir_ / "fields" / "index.json", index.dump(1));
  write_atomically(xdmf_, x);
}

GridData read_grid(const std::filesystem::path& h5_file, const std::string& grid_name) {
  const H5File file(h5_file, H5File::Mode::read);
  const std::string prefix = grid_name + "/";
  GridData d;
  std::size_t grid_rank = 0;  // axes of a scalar field's dataset
  if (file.has(prefix + "x")) {
    d.kind = "cartesian";
    grid_rank = file.has(prefix + "z") ? 3 : 2;
    for (std::size_t a = 0; a < grid_rank; ++a) {
      d.axes[a] = file.read_whole(prefix + axis_names[a]);
      d.nodes[a] = static_cast<long>(d.axes[a].size());
    }
  } else if (file.has(prefix + "xyz")) {
    const std::vector<hsize_t> s = file.shape(prefix + "xyz");
    d.kind = s.size() == 2 ? "particles" : "curvilinear";
    grid_rank = s.size() - 1;
    for (std::size_t a = 0; a < grid_rank; ++a)
      d.nodes[a] = static_cast<long>(s[grid_rank - 1 - a]);
    d.xyz = file.read_whole(prefix + "xyz");
  } else {
    throw std::runtime_error(h5_file.string() + ": no grid '" + grid_name + "'");
  }
  for (const std::string& name : file.names(grid_name)) {
    if (name == "x" || name == "y" || name == "z" || name == "xyz") continue;
    const std::vector<hsize_t> s = file.shape(prefix + name);
    d.components[name] = s.size() > grid_rank ? static_cast<int>(s.back()) : 1;
    d.fields[name] = file.read_whole(prefix + name);
  }
  return d;
}

}  // namespace parallax
