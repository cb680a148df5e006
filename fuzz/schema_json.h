#pragma once
// The solvers' option schemas as JSON: fuzz_scene reads them from fuzz/solver_schemas.json (so that
// it links only the scene reader, not every solver), and tests/validation/test_fuzz_schemas.cpp
// checks that file against the schemas the solvers declare.
#include <nlohmann/json.hpp>

#include <string>

#include "core/options.h"
#include "core/scene.h"

namespace parallax::fuzz {

inline nlohmann::json value_to_json(const OptionValue& v) {
  return {{"type", v.index()},
          {"value", std::visit([](const auto& x) { return nlohmann::json(x); }, v)}};
}

// The alternative the variant holds is kept (an integer option's fallback is a long, not a double).
inline OptionValue value_from_json(const nlohmann::json& j) {
  const nlohmann::json& v = j.at("value");
  switch (j.at("type").get<std::size_t>()) {
    case 0:
      return v.get<bool>();
    case 1:
      return v.get<long>();
    case 2:
      return v.get<double>();
    case 3:
      return v.get<std::string>();
    default:
      return v.get<std::vector<double>>();
  }
}

inline nlohmann::json schemas_to_json(const SolverSchemas& schemas) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [solver, schema] : schemas) {
    nlohmann::json specs = nlohmann::json::array();
    for (const OptionSpec& s : schema) {
      nlohmann::json j = {{"key", s.key},
                          {"kind", static_cast<int>(s.kind)},
                          {"fallback", value_to_json(s.fallback)},
                          {"help", s.help},
                          {"choices", s.choices}};
      if (s.min) j["min"] = *s.min;
      if (s.max) j["max"] = *s.max;
      specs.push_back(std::move(j));
    }
    out[solver] = std::move(specs);
  }
  return out;
}

inline SolverSchemas schemas_from_json(const nlohmann::json& in) {
  SolverSchemas schemas;
  for (const auto& [solver, specs] : in.items()) {
    OptionSchema& schema = schemas[solver];
    for (const auto& j : specs) {
      OptionSpec s;
      s.key = j.at("key").get<std::string>();
      s.kind = static_cast<OptionKind>(j.at("kind").get<int>());
      s.fallback = value_from_json(j.at("fallback"));
      s.help = j.at("help").get<std::string>();
      s.choices = j.at("choices").get<std::vector<std::string>>();
      if (j.contains("min")) s.min = j["min"].get<double>();
      if (j.contains("max")) s.max = j["max"].get<double>();
      schema.push_back(std::move(s));
    }
  }
  return schemas;
}

}  // namespace parallax::fuzz
