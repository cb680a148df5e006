#include "core/summary.h"

#include <sys/resource.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/text_file.h"

namespace parallax {

using nlohmann::json;

namespace {

// JSON has no NaN or infinity: a metric that is not finite is written as null.
json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

}  // namespace

json metrics_json(const Metrics& m) {
  json out = json::object();
  for (const auto& [k, v] : m) out[k] = number(v);
  return out;
}

Metrics metrics_from_json(const json& j) {
  Metrics m;
  for (const auto& [k, v] : j.items()) m[k] = v.is_null() ? NAN : v.get<double>();
  return m;
}

void write_summary(const std::filesystem::path& file, const Summary& s) {
  json j;
  j["scene"] = s.scene;
  j["scene_file"] = s.scene_file;
  j["solver"] = s.solver;
  j["level"] = s.level;
  j["resolution"] = {{"cells", s.resolution.cells},
                     {"particles", s.resolution.particles},
                     {"unknowns", s.resolution.unknowns},
                     {"h", number(s.resolution.h)}};
  j["steps"] = s.steps;
  j["time"] = number(s.time);
  j["end_time"] = number(s.end_time);
  j["wall_seconds"] = number(s.wall_seconds);
  j["peak_memory_mb"] = number(s.peak_memory_mb);
  j["threads"] = s.threads;
  j["mpi_ranks"] = s.mpi_ranks;
  j["status"] = s.status;
  j["message"] = s.message;
  j["metrics"] = metrics_json(s.metrics);
  j["errors"] = metrics_json(s.errors);
  j["groups"] = metrics_json(s.groups);
  j["version"] = s.version;
  write_atomically(file, j.dump(2) + "\n");
}

Summary read_summary(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read summary");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not a summary.json (" + e.what() + ")");
  }
  Summary s;
  s.scene = j.value("scene", "");
  s.scene_file = j.value("scene_file", "");
  s.solver = j.value("solver", "");
  s.level = j.value("level", 0);
  const auto& r = j.at("resolution");
  s.resolution.cells = r.value("cells", std::vector<long>{});
  s.resolution.particles = r.value("particles", 0L);
  s.resolution.unknowns = r.value("unknowns", 0L);
  s.resolution.h = r["h"].is_null() ? NAN : r.value("h", 0.0);
  s.steps = j.value("steps", 0L);
  auto get = [&](const char* key) { return j[key].is_null() ? NAN : j.value(key, 0.0); };
  s.time = get("time");
  s.end_time = get("end_time");
  s.wall_seconds = get("wall_seconds");
  s.peak_memory_mb = get("peak_memory_mb");
  s.threads = j.value("threads", 1);
  s.mpi_ranks = j.value("mpi_ranks", 1);
  s.status = j.value("status", "");
  s.message = j.value("message", "");
  s.metrics = metrics_from_json(j.at("metrics"));
  s.errors = metrics_from_json(j.at("errors"));
  s.groups = metrics_from_json(j.value("groups", json::object()));
  s.version = j.value("version", "");
  return s;
}

Metrics reference_errors(const Metrics& metrics, const std::map<std::string, double>& reference) {
  Metrics errors;
  for (const auto& [name, ref] : reference) {
    const auto it = metrics.find(name);
    if (it == metrics.end() || ref == 0.0) continue;
    errors[name] = std::abs(it->second - ref) / std::abs(ref);
  }
  return errors;
}

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

}  // namespace parallax
