#pragma once
// The parts of the scene loader (scene*.cpp); not for use outside core.
#include "core/scene.h"
#include "core/yaml_reader.h"

namespace parallax::scene_parse {

Fluid fluid(const YamlNode& node);
Domain domain(const YamlNode& node);
std::vector<Body> bodies(const YamlNode& node, const Domain& domain);
InitialState initial(const YamlNode& node, const Domain& domain);
TimeControl time(const YamlNode& node, const Scene& scene);
OutputControl output(const YamlNode& node);
MonitorControl monitor(const YamlNode& node, const Scene& scene);
Reference reference(const YamlNode& node);
std::vector<Check> checks(const YamlNode& node, const SolverSchemas& schemas);
std::vector<SweepSpec> sweeps(const YamlNode& node, const SolverSchemas& schemas);
std::map<std::string, SolverBlock> solvers(const YamlNode& node, const Domain& domain,
                                           const SolverSchemas& schemas);
// Rules that tie keys together (a Gerstner wave needs gravity, periodic sides come in pairs, ...).
void check_consistency(const YamlNode& root, const Scene& scene);

}  // namespace parallax::scene_parse
