// What fuzz_table found (scripts/fuzz.sh, issue 25), kept as tests: read_table dropped an empty
// last value (std::getline stops at the final ','), so the row was short, and Table::column threw
// std::out_of_range ("vector::_M_range_check") out of a shipped file, cylinder_dfg_benchmark.csv,
// whose recirculation-length rows have no high-precision value. Now an empty value reads as NaN
// and a ragged row is an InputError naming the file and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "validation/reference_data.h"

namespace parallax {
namespace {

TEST(FuzzRegressions, EmptyLastValueReadsAsNaN) {
  const Table t = read_table(reference_dir() / "cylinder_dfg_benchmark.csv");
  const std::vector<double> value = t.column("value");
  ASSERT_EQ(value.size(), t.rows.size());
  int empty = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    ASSERT_EQ(t.rows[r].size(), t.columns.size());
    empty += std::isnan(value[r]);
  }
  EXPECT_GE(empty, 1);                   // the recirculation lengths have no value
  EXPECT_LT(empty, int(t.rows.size()));  // the others have
  EXPECT_NEAR(t.column("band_low").front(), 5.57, 1e-12);
}

TEST(FuzzRegressions, RaggedRowIsAnInputErrorNamingTheLine) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("parallax_fuzz_table_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "# a table\nx,y,z\n1,2,3\n4,5\n";
  try {
    read_table(file);
    ADD_FAILURE() << "read a ragged table";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":4: 2 values, the header has 3 columns");
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace parallax
