// fuzz/solver_schemas.json, the option schemas fuzz_scene validates scenes against, is the solvers'
// own: the fuzz build links only the scene reader, so this keeps its copy from going stale.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fuzz/schema_json.h"
#include "validation/registry.h"

namespace parallax {
namespace {

TEST(FuzzSchemas, RecordedSchemasAreTheSolvers) {
  const auto file = std::filesystem::path(PARALLAX_SOURCE_DIR) / "fuzz" / "solver_schemas.json";
  std::ifstream in(file);
  ASSERT_TRUE(in) << "cannot read " << file;
  const nlohmann::json recorded = nlohmann::json::parse(in);
  const nlohmann::json actual = fuzz::schemas_to_json(solver_schemas());
  if (recorded != actual) {
    std::ofstream("solver_schemas.json") << actual.dump(1) << "\n";
    ADD_FAILURE() << file << " differs from the solvers' schemas; the current ones are in "
                  << std::filesystem::absolute("solver_schemas.json") << ": copy them over it";
  }
  // What fuzz_scene reads back is what was recorded: every spec, its fallback's type included.
  EXPECT_EQ(fuzz::schemas_to_json(fuzz::schemas_from_json(recorded)), recorded);
  EXPECT_EQ(recorded.size(), solver_schemas().size());
}

}  // namespace
}  // namespace parallax
