// H5File, Output/FieldSeries (with the XDMF index ParaView reads), Checkpoint and the grids.
// Every test passes serially and on 2 ranks; there the blocks are split across the ranks.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/grid.h"
#include "core/io/h5.h"
#include "core/output.h"
#include "core/parallel.h"
#include "tests/core/temp_dir.h"

namespace parallax {
namespace {

namespace fs = std::filesystem;

using core_testing::TempDir;

// This rank's contiguous share of `global` along `axis`.
Block split(const std::array<long, 3>& global, int axis) {
  Block b = Block::whole(global);
  const long n = global[axis];
  b.start[axis] = n * rank() / ranks();
  b.count[axis] = n * (rank() + 1) / ranks() - b.start[axis];
  return b;
}

// The documented convention: node blocks hold one more node on the last rank of each axis.
Block nodes_of(const Block& cells, int dim) {
  Block b = cells;
  for (int a = 0; a < dim; ++a) {
    b.global[a] += 1;
    if (cells.start[a] + cells.count[a] == cells.global[a]) b.count[a] += 1;
  }
  return b;
}

Block cells_of(const Block& nodes, int dim) {
  Block b = nodes;
  for (int a = 0; a < dim; ++a) {
    b.global[a] -= 1;
    if (nodes.start[a] + nodes.count[a] == nodes.global[a]) b.count[a] -= 1;
  }
  return b;
}

double value(long i, long j, long k, int c, double t = 0.0) {
  return t + i + 10.0 * j + 100.0 * k + 0.25 * c;
}

// This rank's values of `value` over a block, i fastest, components interleaved.
std::vector<double> fill(const Block& b, int components, double t = 0.0) {
  std::vector<double> v;
  for (long k = b.start[2]; k < b.start[2] + b.count[2]; ++k)
    for (long j = b.start[1]; j < b.start[1] + b.count[1]; ++j)
      for (long i = b.start[0]; i < b.start[0] + b.count[0]; ++i)
        for (int c = 0; c < components; ++c) v.push_back(value(i, j, k, c, t));
  return v;
}

void expect_whole(const std::vector<double>& got, const std::array<long, 3>& global, int components,
                  double t = 0.0) {
  const std::vector<double> want = fill(Block::whole(global), components, t);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t n = 0; n < want.size(); ++n) EXPECT_DOUBLE_EQ(got[n], want[n]) << "at " << n;
}

TEST(H5File, ScalarsAndTextRoundTrip) {
  TempDir dir;
  const fs::path file = dir.path() / "scalars.h5";
  const std::string text = "line one\nline \"two\" — ünïcode";
  {
    H5File f(file, H5File::Mode::create);
    f.write_scalar("time", 0.125);
    f.write_scalar("step", 42L);
    f.write_scalar("deep/group/negative", -7L);
    f.write_text("scene", text);
    f.write_text("empty", "");
    f.close();
  }
  H5File f(file, H5File::Mode::read);
  EXPECT_DOUBLE_EQ(f.read_scalar("time"), 0.125);
  EXPECT_EQ(f.read_integer("step"), 42);
  EXPECT_EQ(f.read_integer("deep/group/negative"), -7);
  EXPECT_EQ(f.read_text("scene"), text);
  EXPECT_EQ(f.read_text("empty"), "");
  EXPECT_TRUE(f.has("deep/group/negative"));
  EXPECT_TRUE(f.has("deep/group"));
  EXPECT_FALSE(f.has("deep/nothing/here"));
  EXPECT_FALSE(f.has("missing"));
  EXPECT_TRUE(f.shape("time").empty());
}

TEST(H5File, WholeArraysRoundTrip) {
  TempDir dir;
  const fs::path file = dir.path() / "whole.h5";
  const std::vector<double> axis{0.0, 0.5, 1.25, 3.0};
  const std::vector<long> table{3, -1, 1L << 40};
  {
    H5File f(file, H5File::Mode::create);
    f.write_whole("grid/axis", std::span<const double>(axis));
    f.write_whole("grid/table", std::span<const long>(table));
    f.write_whole("grid/none", std::span<const double>());
  }
  H5File f(file, H5File::Mode::read);
  EXPECT_EQ(f.read_whole("grid/axis"), axis);
  EXPECT_EQ(f.read_whole_integers("grid/table"), table);
  EXPECT_TRUE(f.read_whole("grid/none").empty());
  EXPECT_EQ(f.shape("grid/axis"), std::vector<hsize_t>{4});
  EXPECT_EQ(f.names("grid"), (std::vector<std::string>{"axis", "none", "table"}));
}

TEST(H5File, Blocks2DWithComponents) {
  TempDir dir;
  const fs::path file = dir.path() / "blocks.h5";
  const std::array<long, 3> global{6, 5, 1};
  const Block mine = split(global, 1);
  if (ranks() == 2) {
    EXPECT_LT(mine.count[1], global[1]);  // really distributed
  }
  // All on rank 0: the other ranks hold empty blocks and must still take part.
  Block lopsided = Block::whole(global);
  if (rank() != 0) lopsided.count = {0, 0, 0};
  {
    H5File f(file, H5File::Mode::create);
    f.write("velocity", fill(mine, 3), mine, 3);
    f.write("pressure", fill(mine, 1), mine);
    f.write("lopsided", fill(lopsided, 2), lopsided, 2);
  }
  H5File f(file, H5File::Mode::read);
  EXPECT_EQ(f.shape("velocity"), (std::vector<hsize_t>{5, 6, 3}));
  EXPECT_EQ(f.shape("pressure"), (std::vector<hsize_t>{5, 6}));
  std::vector<double> local(mine.local_size() * 3);
  f.read("velocity", local, mine, 3);
  EXPECT_EQ(local, fill(mine, 3));
  expect_whole(f.read_whole("velocity"), global, 3);
  expect_whole(f.read_whole("pressure"), global, 1);
  expect_whole(f.read_whole("lopsided"), global, 2);
  std::vector<double> wrong(mine.local_size());
  EXPECT_THROW(f.read("velocity", wrong, mine, 1), std::runtime_error);  // shape mismatch
}

TEST(H5File, Blocks3DWithComponents) {
  TempDir dir;
  const fs::path file = dir.path() / "blocks3d.h5";
  const std::array<long, 3> global{4, 3, 5};
  const Block mine = split(global, 2);
  {
    H5File f(file, H5File::Mode::create);
    f.write("solver/t", fill(mine, 1), mine);
    f.write("solver/w", fill(mine, 2), mine, 2);
  }
  H5File f(file, H5File::Mode::read);
  EXPECT_EQ(f.shape("solver/t"), (std::vector<hsize_t>{5, 3, 4}));
  EXPECT_EQ(f.shape("solver/w"), (std::vector<hsize_t>{5, 3, 4, 2}));
  std::vector<double> local(mine.local_size() * 2);
  f.read("solver/w", local, mine, 2);
  EXPECT_EQ(local, fill(mine, 2));
  expect_whole(f.read_whole("solver/t"), global, 1);
  expect_whole(f.read_whole("solver/w"), global, 2);
}

TEST(H5File, ConcatenatedByRank) {
  TempDir dir;
  const fs::path file = dir.path() / "particles.h5";
  const long n = rank() + 2;                                         // ranks hold different counts
  const long before = static_cast<long>(rank()) * (rank() + 3) / 2;  // sum of (r + 2) below
  std::vector<double> xyz;
  for (long p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) xyz.push_back(value(before + p, 0, 0, c));
  long offset = -1;
  {
    H5File f(file, H5File::Mode::create);
    offset = f.write_concatenated("xyz", xyz, 3);
    f.write_concatenated("nothing", std::span<const double>());
  }
  EXPECT_EQ(offset, before);
  const long total = sum_all(n);
  H5File f(file, H5File::Mode::read);
  EXPECT_EQ(f.shape("xyz"), (std::vector<hsize_t>{static_cast<hsize_t>(total), 3}));
  expect_whole(f.read_whole("xyz"), {total, 1, 1}, 3);
  EXPECT_EQ(f.shape("nothing"), std::vector<hsize_t>{0});
}

TEST(H5File, ErrorsNameFileAndDataset) {
  TempDir dir;
  const fs::path missing = dir.path() / "missing.h5";
  try {
    H5File f(missing, H5File::Mode::read);
    ADD_FAILURE() << "opened a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  H5File f(dir.path() / "some.h5", H5File::Mode::create);
  f.write_scalar("x", 1.0);
  try {
    f.read_scalar("no/such/set");
    ADD_FAILURE() << "read a missing dataset";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/set"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("some.h5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(f.write_scalar("x", 2.0), std::runtime_error);  // exists already
}

TEST(Grid, UniformCartesian) {
  const auto g = CartesianGrid::uniform(2, Vec(0, -1, 0), Vec(2, 1, 0), {4, 8, 1});
  EXPECT_EQ(g.dim(), 2);
  EXPECT_EQ(g.cells(0), 4);
  EXPECT_EQ(g.cells(1), 8);
  EXPECT_EQ(g.cell_count(), 32u);
  EXPECT_DOUBLE_EQ(g.min_width(), 0.25);
  EXPECT_TRUE(g.is_uniform(0));
  EXPECT_TRUE(g.is_uniform(1));
  EXPECT_DOUBLE_EQ(g.face(0, 2), 1.0);
  EXPECT_DOUBLE_EQ(g.centre(1, 0), -0.875);
  EXPECT_EQ(g.lo(), Vec(0, -1, 0));
  EXPECT_EQ(g.hi(), Vec(2, 1, 0));
  EXPECT_THROW(CartesianGrid::uniform(2, Vec(0, 0, 0), Vec(0, 1, 0), {4, 4, 1}), InputError);
  EXPECT_THROW(CartesianGrid::uniform(3, Vec(0, 0, 0), Vec(1, 1, 1), {4, 4, 0}), InputError);
}

TEST(Grid, StretchedTanhIsSymmetricAndClustered) {
  const double beta = 2.0;
  const auto g = CartesianGrid::stretched(3, Vec(0, 0, 1), Vec(2, 1, 3), {16, 8, 4}, {beta, 0, 1});
  EXPECT_EQ(g.cell_count(), 16u * 8u * 4u);
  const auto& f = g.faces(0);
  EXPECT_EQ(f.front(), 0.0);
  EXPECT_EQ(f.back(), 2.0);
  for (int i = 0; i <= 16; ++i) EXPECT_NEAR(f[i] - 0.0, 2.0 - f[16 - i], 1e-14);
  const double s = 0.25;  // face 4 of 16
  EXPECT_NEAR(f[4], 2.0 * (1 + std::tanh(beta * (2 * s - 1)) / std::tanh(beta)) / 2, 1e-14);
  EXPECT_LT(g.width(0, 0), g.width(0, 8));  // clustered at the ends
  EXPECT_DOUBLE_EQ(g.min_width(), g.width(0, 0));
  EXPECT_FALSE(g.is_uniform(0));
  EXPECT_TRUE(g.is_uniform(1));
  EXPECT_EQ(g.lo(), Vec(0, 0, 1));
  EXPECT_EQ(g.hi(), Vec(2, 1, 3));
}

TEST(Grid, FromFacesValidates) {
  const auto g = CartesianGrid::from_faces(2, {{{0, 1, 3}, {0, 2}, {}}});
  EXPECT_EQ(g.cell_count(), 2u);
  EXPECT_DOUBLE_EQ(g.min_width(), 1.0);
  EXPECT_THROW(CartesianGrid::from_faces(2, {{{0, 1, 1}, {0, 2}, {}}}), InputError);
  EXPECT_THROW(CartesianGrid::from_faces(2, {{{0, 2, 1}, {0, 2}, {}}}), InputError);
  EXPECT_THROW(CartesianGrid::from_faces(3, {{{0, 1}, {0, 2}, {0}}}), InputError);
}

TEST(Grid, ParticleSetResizeKeepsScalarsAligned) {
  ParticleSet p;
  p.scalars["mass"] = {};
  p.scalars["rho"] = {};
  p.resize(5);
  EXPECT_EQ(p.size(), 5u);
  EXPECT_EQ(p.z.size(), 5u);
  EXPECT_EQ(p.scalars["mass"].size(), 5u);
  EXPECT_EQ(p.scalars["rho"].size(), 5u);
}

// The grids of the output tests: values depend on the time so that each file differs.
const std::array<long, 3> flow_cells{6, 4, 1}, box_cells{4, 3, 5}, label_nodes{5, 4, 1};
CartesianGrid flow_grid() {
  return CartesianGrid::uniform(2, Vec(0, 0, 0), Vec(3, 2, 0), {6, 4, 1});
}
CartesianGrid box_grid() {
  return CartesianGrid::stretched(3, Vec(0, 0, 0), Vec(1, 2, 1), {4, 3, 5}, {1.5, 0.0, 1.0});
}

// This rank's particles: rank r holds r + 2, after those of lower ranks.
Block particle_block() {
  const long n = rank() + 2, before = static_cast<long>(rank()) * (rank() + 3) / 2;
  return {{sum_all(n), 1, 1}, {before, 0, 0}, {n, 1, 1}};
}

void write_flow(Output& out, double t) {
  const Block cells = split(flow_cells, 1);
  const auto p = fill(cells, 1, t), u = fill(cells, 3, t), phi = fill(nodes_of(cells, 2), 1, t);
  const FieldView fields[] = {{"p", Centering::cell, 1, p},
                              {"velocity", Centering::cell, 3, u},
                              {"phi", Centering::node, 1, phi}};
  out.cartesian("flow", flow_grid(), cells, fields);
}

void write_others(Output& out, double t) {
  const Block box = split(box_cells, 2);
  const auto temperature = fill(box, 1, t), u = fill(nodes_of(box, 3), 3, t);
  const FieldView box_fields[] = {{"T", Centering::cell, 1, temperature},
                                  {"u", Centering::node, 3, u}};
  out.cartesian("box", box_grid(), box, box_fields);
  const Block nodes = split(label_nodes, 1);
  const auto xyz = fill(nodes, 3, t), rho = fill(nodes, 1, t), w = fill(cells_of(nodes, 2), 1, t);
  const FieldView label_fields[] = {{"rho", Centering::node, 1, rho},
                                    {"vorticity", Centering::cell, 1, w}};
  out.curvilinear("labels", nodes, xyz, label_fields);
  const Block mine = particle_block();
  const auto positions = fill(mine, 3, t), mass = fill(mine, 1, t), v = fill(mine, 3, t);
  const FieldView particle_fields[] = {{"mass", Centering::node, 1, mass},
                                       {"velocity", Centering::node, 3, v}};
  out.particles("particles", positions, particle_fields);
}

void check_cartesian(const fs::path& file, double t) {
  const GridData flow = read_grid(file, "flow");
  EXPECT_EQ(flow.kind, "cartesian");
  EXPECT_EQ(flow.nodes, (std::array<long, 3>{7, 5, 1}));
  EXPECT_EQ(flow.axes[0], flow_grid().faces(0));
  EXPECT_EQ(flow.axes[1], flow_grid().faces(1));
  expect_whole(flow.fields.at("p"), flow_cells, 1, t);
  expect_whole(flow.fields.at("velocity"), flow_cells, 3, t);
  expect_whole(flow.fields.at("phi"), {7, 5, 1}, 1, t);
  EXPECT_EQ(flow.components.at("velocity"), 3);
  EXPECT_EQ(flow.components.at("p"), 1);
}

void check_others(const fs::path& file, double t) {
  const GridData box = read_grid(file, "box");
  EXPECT_EQ(box.nodes, (std::array<long, 3>{5, 4, 6}));
  for (int a = 0; a < 3; ++a) EXPECT_EQ(box.axes[a], box_grid().faces(a));
  expect_whole(box.fields.at("T"), box_cells, 1, t);
  expect_whole(box.fields.at("u"), {5, 4, 6}, 3, t);
  EXPECT_EQ(box.components.at("u"), 3);
  const GridData labels = read_grid(file, "labels");
  EXPECT_EQ(labels.kind, "curvilinear");
  EXPECT_EQ(labels.nodes, label_nodes);
  expect_whole(labels.xyz, label_nodes, 3, t);
  expect_whole(labels.fields.at("rho"), label_nodes, 1, t);
  expect_whole(labels.fields.at("vorticity"), {4, 3, 1}, 1, t);
  const GridData particles = read_grid(file, "particles");
  const long total = particle_block().global[0];
  EXPECT_EQ(particles.kind, "particles");
  EXPECT_EQ(particles.nodes, (std::array<long, 3>{total, 1, 1}));
  expect_whole(particles.xyz, {total, 1, 1}, 3, t);
  expect_whole(particles.fields.at("mass"), {total, 1, 1}, 1, t);
  expect_whole(particles.fields.at("velocity"), {total, 1, 1}, 3, t);
  EXPECT_EQ(particles.components.at("velocity"), 3);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

std::set<std::string> matches(const std::string& text, const std::string& pattern) {
  std::set<std::string> found;
  const std::regex re(pattern);
  for (std::sregex_iterator m(text.begin(), text.end(), re), end; m != end; ++m)
    found.insert((*m)[1]);
  return found;
}

// What ParaView needs: the times, the topologies, and every referenced dataset with the declared
// dimensions.
void check_xdmf(const fs::path& dir, const std::set<std::string>& times,
                const std::set<std::string>& topologies) {
  const std::string x = read_text(dir / "fields.xdmf");
  EXPECT_NE(x.find(R"(<Xdmf Version="3.0")"), std::string::npos);
  EXPECT_NE(x.find(R"(GridType="Collection" CollectionType="Temporal")"), std::string::npos);
  EXPECT_EQ(matches(x, R"(<Time Value="([^"]+)\")"), times);
  EXPECT_EQ(matches(x, R"(TopologyType="([^"]+)\")"), topologies);
  const std::regex item(R"#(<DataItem Dimensions="([0-9 ]+)"[^>]*>([^<:]+):(/[^<]+)</DataItem>)#");
  int items = 0;
  for (std::sregex_iterator m(x.begin(), x.end(), item), end; m != end; ++m, ++items) {
    std::vector<hsize_t> dims;
    std::istringstream in((*m)[1].str());
    for (hsize_t d; in >> d;) dims.push_back(d);
    const H5File file(dir / (*m)[2].str(), H5File::Mode::read);
    ASSERT_TRUE(file.has((*m)[3])) << (*m)[0];
    EXPECT_EQ(file.shape((*m)[3]), dims) << (*m)[0];
  }
  EXPECT_GT(items, 0);
  EXPECT_FALSE(fs::exists(dir / "fields.xdmf.tmp"));
}

TEST(Output, SeriesOfFourGridsRoundTrip) {
  TempDir dir;
  {
    FieldSeries series(dir.path());
    for (int n = 0; n < 3; ++n) {
      Output out = series.begin(0.5 * n, 10L * n);
      write_flow(out, 0.5 * n);
      write_others(out, 0.5 * n);
      series.commit(out);
    }
    EXPECT_EQ(series.size(), 3u);
    EXPECT_EQ(series.xdmf_path(), dir.path() / "fields.xdmf");
  }
  for (int n = 0; n < 3; ++n) {
    const fs::path file = dir.path() / fmt::format("fields/{:06d}.h5", n);
    check_cartesian(file, 0.5 * n);
    check_others(file, 0.5 * n);
    const H5File h5(file, H5File::Mode::read);
    EXPECT_DOUBLE_EQ(h5.read_scalar("time"), 0.5 * n);
    EXPECT_EQ(h5.read_integer("step"), 10L * n);
  }
  check_xdmf(dir.path(), {"0", "0.5", "1"}, {"2DRectMesh", "3DRectMesh", "2DSMesh", "Polyvertex"});
  const std::string x = read_text(dir.path() / "fields.xdmf");
  EXPECT_EQ(count(x, R"(CollectionType="Spatial")"), 3u);  // one per time: several grids
  EXPECT_EQ(count(x, "<Grid "), count(x, "</Grid>"));
  EXPECT_NE(x.find(R"(TopologyType="2DRectMesh" Dimensions="5 7")"), std::string::npos);
  EXPECT_NE(x.find(R"(TopologyType="3DRectMesh" Dimensions="6 4 5")"), std::string::npos);
  EXPECT_NE(x.find(R"(AttributeType="Vector" Center="Node")"), std::string::npos);
  EXPECT_NE(x.find(R"(>fields/000001.h5:/flow/velocity<)"), std::string::npos);
}

TEST(Output, ResumeKeepsEntriesUpToTheRestartTime) {
  TempDir dir;
  {
    FieldSeries series(dir.path());
    for (int n = 0; n < 3; ++n) {
      Output out = series.begin(0.5 * n, n);
      write_flow(out, 0.5 * n);
      series.commit(out);
    }
  }
  const std::string before = read_text(dir.path() / "fields.xdmf");
  MPI_Barrier(world());  // every rank has read it before rank 0 rewrites it below
  EXPECT_EQ(count(before, "Spatial"), 0u);  // one grid: each step is the grid itself
  EXPECT_EQ(count(before, R"(GridType="Uniform")"), 3u);
  FieldSeries series(dir.path(), true, 0.5);
  EXPECT_EQ(series.size(), 2u);
  Output out = series.begin(0.75, 7);
  write_flow(out, 0.75);
  series.commit(out);
  EXPECT_EQ(series.size(), 3u);
  check_xdmf(dir.path(), {"0", "0.5", "0.75"}, {"2DRectMesh"});
  check_cartesian(dir.path() / "fields/000002.h5", 0.75);
  EXPECT_FALSE(fs::exists(dir.path() / "fields/000003.h5"));
}

void write_checkpoint(const fs::path& path, double marker, const std::function<void()>& hook = {}) {
  const std::array<long, 3> global{5, 6, 1};
  const Block mine = split(global, 1);
  const std::vector<double> axis{0.0, marker, 2.0};
  Checkpoint c = Checkpoint::create(path);
  c.write("time", marker);
  c.write("step", 12L);
  c.write("scene", std::string("name: cavity\n"));
  c.write("solver/axis", std::span<const double>(axis));
  c.write("solver/u", fill(mine, 2, marker), mine, 2);
  c.commit(hook);
}

void expect_checkpoint(const fs::path& path, double marker) {
  const Checkpoint c = Checkpoint::open(path);
  EXPECT_DOUBLE_EQ(c.number("time"), marker);
  EXPECT_EQ(c.integer("step"), 12);
  EXPECT_EQ(c.text("scene"), "name: cavity\n");
  EXPECT_EQ(c.array("solver/axis"), (std::vector<double>{0.0, marker, 2.0}));
  EXPECT_TRUE(c.has("solver/u"));
  EXPECT_FALSE(c.has("solver/v"));
  const Block mine = split({5, 6, 1}, 1);
  std::vector<double> u(mine.local_size() * 2);
  c.read("solver/u", u, mine, 2);
  EXPECT_EQ(u, fill(mine, 2, marker));
  MPI_Barrier(world());  // every rank has read it before rank 0 may rename another over it
}

TEST(Checkpoint, RoundTrip) {
  TempDir dir;
  const fs::path path = dir.path() / "run" / "checkpoint.h5";
  write_checkpoint(path, 1.5);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir.path() / "run" / "checkpoint.h5.tmp"));
  expect_checkpoint(path, 1.5);
}

TEST(Checkpoint, OpenRejectsWhatIsNotOne) {
  TempDir dir;
  const auto expect_rejected = [](const fs::path& path) {
    try {
      Checkpoint::open(path);
      ADD_FAILURE() << "opened " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string() + ": not a Parallax checkpoint ("),
                std::string::npos)
          << e.what();
    }
  };
  expect_rejected(dir.path() / "missing.h5");
  if (is_root()) std::ofstream(dir.path() / "text.h5") << "not hdf5\n";
  MPI_Barrier(world());
  expect_rejected(dir.path() / "text.h5");
  {
    H5File other(dir.path() / "other.h5", H5File::Mode::create);
    other.write_scalar("time", 1.0);
  }
  expect_rejected(dir.path() / "other.h5");
}

TEST(Checkpoint, InterruptedCommitKeepsThePreviousOne) {
  TempDir dir;
  const fs::path path = dir.path() / "checkpoint.h5";
  write_checkpoint(path, 1.0);  // A
  const auto crash = [] { throw std::runtime_error("simulated crash before rename"); };
  EXPECT_THROW(write_checkpoint(path, 2.0, crash), std::runtime_error);  // B never lands
  EXPECT_TRUE(fs::exists(dir.path() / "checkpoint.h5.tmp"));             // stale B
  expect_checkpoint(path, 1.0);
  write_checkpoint(path, 3.0);  // the stale .tmp does not get in the way
  EXPECT_FALSE(fs::exists(dir.path() / "checkpoint.h5.tmp"));
  expect_checkpoint(path, 3.0);
}

}  // namespace
}  // namespace parallax
