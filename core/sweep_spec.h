#pragma once
// A parameter sweep: the keys a `parallax sweep` varies and the values each takes (the product of
// the axes is run, one point per combination). A scene lists the sweeps `parallax report` runs
// under `sweeps:` (docs/scenes.md, "Sweeps"); the command line gives them with --vary.
#include <string>
#include <vector>

namespace parallax {

struct SweepAxis {
  std::string key;                  // a dotted scene key, as --set takes it
  std::vector<std::string> values;  // each as --set KEY=VALUE gets it
};

struct SweepSpec {
  std::string name, solver, about;
  int level = 0;
  std::vector<SweepAxis> axes;   // the first is the map's horizontal axis
  std::vector<std::string> set;  // further overrides of every point, "key=value"
  bool beyond_bounds = false;    // run steps above the solver's bound (RunOptions::beyond_bounds)
  double time_limit = 600.0;     // wall seconds per run before it counts as a hang
};

// The values of one axis from "a,b,c" (taken as written) or "START:STOP:N" (N evenly spaced,
// both ends included) or "START:STOP:N:log" (N geometrically spaced; START, STOP > 0). Throws
// InputError naming `where` for anything else.
std::vector<std::string> sweep_values(const std::string& text, const std::string& where);
// "KEY=VALUES" as --vary takes it.
SweepAxis parse_sweep_axis(const std::string& text);
// Every combination of the axes' values, the first axis varying fastest.
std::vector<std::vector<std::string>> sweep_points(const std::vector<SweepAxis>& axes);

}  // namespace parallax
