// libFuzzer target: the scene reader with --set overrides (core/scene.h). The input is a scene's
// YAML, then optionally a line "#--set" (a YAML comment, so any scene file is a valid input) and
// one override "dotted.key=value" per line after it. An InputError is the expected answer to a bad
// scene; any other exception, a crash, a leak or undefined behaviour is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/errors.h"
#include "core/scene.h"
#include "fuzz/schema_json.h"

namespace {

const parallax::SolverSchemas& schemas() {
  static const parallax::SolverSchemas s = [] {
    std::ifstream in(PARALLAX_FUZZ_SCHEMAS);
    if (!in) {
      std::fprintf(stderr, "fuzz_scene: cannot read %s\n", PARALLAX_FUZZ_SCHEMAS);
      std::abort();
    }
    return parallax::fuzz::schemas_from_json(nlohmann::json::parse(in));
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  schemas();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string separator = "\n#--set\n";
  const std::size_t cut = input.find(separator);
  const std::string text = input.substr(0, cut);
  std::vector<std::string> overrides;
  if (cut != std::string::npos) {
    std::size_t begin = cut + separator.size();
    while (begin < input.size()) {
      std::size_t end = input.find('\n', begin);
      if (end == std::string::npos) end = input.size();
      overrides.push_back(input.substr(begin, end - begin));
      begin = end + 1;
    }
  }
  try {
    parallax::parse_scene(text, "fuzz.yaml", overrides, schemas());
  } catch (const parallax::InputError&) {
    // the expected answer to a bad scene
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scene: %s escaped the reader: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
