#pragma once
// summary.json: the contract that bench, report and users' scripts read (README, "summary.json").
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/solver.h"

namespace parallax {

struct Summary {
  std::string scene, scene_file, solver;
  int level = 0;
  ResolutionInfo resolution;
  long steps = 0;
  double time = 0.0, end_time = 0.0;
  double wall_seconds = 0.0;    // the run loop's wall time, restarts included
  double peak_memory_mb = 0.0;  // peak resident memory, summed over MPI ranks
  int threads = 1, mpi_ranks = 1;
  std::string status = "ok";  // "ok", "unstable", "failed", "stopped" (asked), "interrupted"
  std::string message;
  Metrics metrics;
  Metrics errors;  // |metric - reference| / |reference| where the scene has one
  std::map<std::string, double> groups;  // the scene's dimensionless groups
  std::string version = PARALLAX_VERSION;
};

void write_summary(const std::filesystem::path& file, const Summary& summary);
Summary read_summary(const std::filesystem::path& file);
Metrics reference_errors(const Metrics& metrics, const std::map<std::string, double>& reference);

// Metrics as a JSON object and back: JSON has no NaN or infinity, so a metric that is not finite
// is written as null and read back as NaN.
nlohmann::json metrics_json(const Metrics& metrics);
Metrics metrics_from_json(const nlohmann::json& object);

// Peak resident memory of this process (MB).
double peak_memory_mb();

}  // namespace parallax
