#include "validation/sweep.h"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/io/text_file.h"
#include "core/run.h"
#include "validation/bench.h"
#include "validation/child_run.h"
#include "validation/figures.h"
#include "validation/registry.h"

namespace parallax {

using nlohmann::json;

int SweepResult::failures() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(),
                                        [](const SweepPoint& p) { return p.status == "failed"; }));
}

namespace {

// ---- the non-finite scan of a run's field files
// --------------------------------------------------

struct Scan {
  std::string file, found;
};

herr_t scan_object(hid_t group, const char* name, const H5O_info_t* info, void* data) {
  auto* scan = static_cast<Scan*>(data);
  if (!scan->found.empty() || info->type != H5O_TYPE_DATASET) return 0;
  const hid_t set = H5Dopen2(group, name, H5P_DEFAULT);
  if (set < 0) return 0;
  const hid_t type = H5Dget_type(set);
  const bool floating = H5Tget_class(type) == H5T_FLOAT;
  H5Tclose(type);
  if (floating) {
    const hid_t space = H5Dget_space(set);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
    std::vector<double> values(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
    if (n > 0 &&
        H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0) {
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i])) {
          scan->found = fmt::format("{}:/{}[{}] = {}", scan->file, name, i, values[i]);
          break;
        }
      }
    }
  }
  H5Dclose(set);
  return 0;
}

// ---- one point
// -----------------------------------------------------------------------------------

std::string last_error_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("error: ", 0) == 0) last = line.substr(7);
  }
  return last;
}

std::string point_label(const SweepSpec& spec, const std::vector<std::string>& values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    s += fmt::format("{}{}={}", i ? " " : "", spec.axes[i].key, values[i]);
  }
  return s;
}

std::vector<std::string> point_overrides(const SweepSpec& spec,
                                         const std::vector<std::string>& values) {
  std::vector<std::string> o = spec.set;
  for (std::size_t i = 0; i < values.size(); ++i) o.push_back(spec.axes[i].key + "=" + values[i]);
  return o;
}

// The solver's bounds at the point, and whether it would take the run without beyond_bounds.
void read_bounds(const SweepOptions& o, const Scene& scene, SweepPoint& p) {
  auto solver = make_solver(o.spec.solver);
  const Resolution& level = scene.level(o.spec.solver, o.spec.level);
  double smallest = INFINITY;
  for (const auto& b : solver->bounds(scene, level)) {
    p.bounds[b.name] = b.dt;
    if (b.dt < smallest) {
      smallest = b.dt;
      p.bound = fmt::format("{}: {}", b.name, b.formula);
    }
  }
  if (std::isfinite(smallest)) p.dt_bound = smallest;
  // The scene as read (beyond_bounds is never set from YAML): what `parallax run` would refuse.
  p.within_bounds = !run_refusal(scene, *solver, o.spec.level, &p.stable_dt).has_value();
}

// How one run of the point ended, as the sweep judges it.
void judge_run(const Summary& s, int exit_code, const std::filesystem::path& dir,
               const std::filesystem::path& log, double time_limit, SweepPoint& p) {
  const bool wrote_summary = std::filesystem::exists(dir / "summary.json");
  if (exit_code == 124) {
    p.status = "failed";
    p.reason = fmt::format(
        "ran past its time limit of {:g} s (a hang, or a point too costly for "
        "the sweep); see {}",
        time_limit, log.string());
    return;
  }
  if (!wrote_summary) {
    const std::string error = last_error_line(log);
    if (exit_code == 1 && !error.empty()) {
      p.status = "refused";
      p.reason = error;
    } else {
      p.status = "failed";
      p.reason = exit_code > 128
                     ? fmt::format("crashed (signal {}); see {}", exit_code - 128, log.string())
                     : fmt::format("exit code {} with no summary.json{}; see {}", exit_code,
                                   error.empty() ? "" : ": " + error, log.string());
    }
    return;
  }
  p.time = s.time, p.end_time = s.end_time, p.steps = s.steps;
  p.metrics = s.metrics, p.errors = s.errors;
  if (s.status == "ok" || (s.status == "unstable" && !s.message.empty())) {
    p.status = s.status;
    p.reason = s.message;
  } else {
    p.status = "failed";
    p.reason = s.status == "unstable" ? "unstable without a reason"
                                      : fmt::format("{}: {}", s.status, s.message);
  }
  const std::string nonfinite = first_nonfinite_field(dir);
  if (!nonfinite.empty()) {
    p.status = "failed";
    p.reason = "a field file holds a non-finite value: " + nonfinite;
  }
  // An ok run whose metric could not be computed (NaN: the label solver's wave so far from the
  // exact one that common sample points fall outside its fluid) stays ok, its point stable; the
  // reason says which metrics, and sweep.csv reads nan for them.
  if (p.status == "ok") {
    std::vector<std::string> nan;
    for (const auto& [k, v] : s.metrics) {
      if (!std::isfinite(v)) nan.push_back(k);
    }
    if (!nan.empty()) {
      p.reason = fmt::format("not computable (NaN): {}", fmt::join(nan, ", "));
    }
  }
}

// ---- files
// ---------------------------------------------------------------------------------------

json spec_json(const SweepOptions& o) {
  json axes = json::array();
  for (const auto& a : o.spec.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  return {{"scene_file", std::filesystem::absolute(o.scene_file).lexically_normal().string()},
          {"solver", o.spec.solver},
          {"level", o.spec.level},
          {"axes", axes},
          {"set", o.spec.set},
          {"beyond_bounds", o.spec.beyond_bounds},
          {"repeat", o.repeat}};
}

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
double number_of(const json& j) {
  return j.is_number() ? j.get<double>() : NAN;
}

json point_json(const SweepPoint& p) {
  return {{"index", p.index},
          {"values", p.values},
          {"status", p.status},
          {"reason", p.reason},
          {"time", number_or_null(p.time)},
          {"end_time", number_or_null(p.end_time)},
          {"steps", p.steps},
          {"runs", p.runs},
          {"wall_seconds", number_or_null(p.wall_seconds)},
          {"dt_bound", number_or_null(p.dt_bound)},
          {"bound", p.bound},
          {"within_bounds", p.within_bounds},
          {"stable_dt", number_or_null(p.stable_dt)},
          {"bounds", metrics_json(p.bounds)},
          {"metrics", metrics_json(p.metrics)},
          {"errors", metrics_json(p.errors)}};
}

SweepPoint point_of(const json& j) {
  SweepPoint p;
  p.index = j.at("index").get<int>();
  p.values = j.at("values").get<std::vector<std::string>>();
  p.status = j.at("status").get<std::string>();
  p.reason = j.at("reason").get<std::string>();
  p.time = number_of(j.at("time"));
  p.end_time = number_of(j.at("end_time"));
  p.steps = j.at("steps").get<long>();
  p.runs = j.at("runs").get<int>();
  p.wall_seconds = number_of(j.at("wall_seconds"));
  p.dt_bound = number_of(j.at("dt_bound"));
  p.bound = j.at("bound").get<std::string>();
  p.within_bounds = j.at("within_bounds").get<bool>();
  if (j.contains("stable_dt")) p.stable_dt = number_of(j.at("stable_dt"));
  p.bounds = metrics_from_json(j.at("bounds"));
  p.metrics = metrics_from_json(j.at("metrics"));
  p.errors = metrics_from_json(j.at("errors"));
  return p;
}

std::string cell(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v)
                          : (std::isnan(v) ? "nan" : fmt::format("{}", v));
}

void write_sweep_csv(const std::filesystem::path& file, const SweepSpec& spec,
                     const std::vector<SweepPoint>& points) {
  std::set<std::string> metrics, errors, bounds;
  for (const auto& p : points) {
    for (const auto& [k, v] : p.bounds) bounds.insert(k);
    for (const auto& [k, v] : p.metrics) metrics.insert(k);
    for (const auto& [k, v] : p.errors) errors.insert(k);
  }
  std::ostringstream out;
  out << "index";
  for (const auto& a : spec.axes) out << "," << csv_cell(a.key);
  out << ",status,reason,time_s,end_time_s,steps,runs,wall_median_s,dt_bound_s,stable_dt_s,"
         "within_bounds,bound";
  for (const auto& b : bounds) out << ",bound:" << csv_cell(b);
  for (const auto& m : metrics) out << ",metric:" << m;
  for (const auto& e : errors) out << ",error:" << e;
  out << "\n";
  for (const auto& p : points) {
    out << p.index;
    for (const auto& v : p.values) out << "," << csv_cell(v);
    out << fmt::format(",{},{},{},{},{},{},{},{},{},{},{}", p.status, csv_cell(p.reason),
                       cell(p.time), cell(p.end_time), p.steps, p.runs, cell(p.wall_seconds),
                       cell(p.dt_bound), cell(p.stable_dt), p.within_bounds ? 1 : 0,
                       csv_cell(p.bound));
    for (const auto& b : bounds) out << "," << (p.bounds.count(b) ? cell(p.bounds.at(b)) : "");
    // A metric the run did not report stays empty; one it reported as NaN reads "nan".
    for (const auto& m : metrics) out << "," << (p.metrics.count(m) ? cell(p.metrics.at(m)) : "");
    for (const auto& e : errors) out << "," << (p.errors.count(e) ? cell(p.errors.at(e)) : "");
    out << "\n";
  }
  write_atomically(file, out.str());
}

std::filesystem::path point_dir(const std::filesystem::path& out, int index) {
  return out / "points" / fmt::format("p{:04d}", index);
}

// The sweep recorded in `out` is this one (same scene, solver, level, axes, overrides): its
// finished points are kept. Another one is refused unless `fresh`.
void claim_out(const SweepOptions& o) {
  const auto file = o.out / "sweep.json";
  const json spec = spec_json(o);
  if (std::filesystem::exists(file) && !o.fresh) {
    json old;
    try {
      std::ifstream in(file);
      old = json::parse(in);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: not a sweep record ({}); give another --out or --force",
                                   file.string(), e.what()));
    }
    if (old != spec) {
      throw InputError(fmt::format(
          "{} holds a different sweep (scene, solver, level, keys, values, --set, "
          "--beyond-bounds or --repeat differ); give another --out, or --force to replace it",
          o.out.string()));
    }
    return;
  }
  if (o.fresh) std::filesystem::remove_all(o.out);
  std::filesystem::create_directories(o.out);
  write_atomically(file, spec.dump(2) + "\n");
}

}  // namespace

std::string first_nonfinite_field(const std::filesystem::path& run_dir) {
  const auto fields = run_dir / "fields";
  if (!std::filesystem::is_directory(fields)) return "";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(fields)) {
    if (e.path().extension() == ".h5") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) return f.string() + ": not readable by HDF5";
    Scan scan{(std::filesystem::path("fields") / f.filename()).string(), ""};
    H5Ovisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, scan_object, &scan);
    H5Fclose(file);
    if (!scan.found.empty()) return scan.found;
  }
  return "";
}

SweepResult run_sweep(const SweepOptions& o) {
  const SweepSpec& spec = o.spec;
  if (spec.axes.empty()) throw InputError("parallax sweep: give at least one --vary KEY=VALUES");
  for (std::size_t i = 0; i < spec.axes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.axes[i].key == spec.axes[j].key) {
        throw InputError(fmt::format("parallax sweep: '{}' is varied twice", spec.axes[i].key));
      }
    }
  }
  // The scene and solver as a whole before anything runs: a misspelt key or an unsupported scene
  // fails here, once, rather than as every point's refusal.
  {
    const Scene base = load_scene_file(o.scene_file, spec.set);
    const Support support = make_solver(spec.solver)->supports(base);
    if (!support.ok) {
      throw InputError(fmt::format("{}: the {} solver does not support scene '{}': {}",
                                   o.scene_file, spec.solver, base.name, support.reason));
    }
    base.level(spec.solver, spec.level);
    // Each key must load with at least one of its values; otherwise it is misspelt, or no value
    // of it is possible, and the sweep has nothing to map.
    for (const auto& a : spec.axes) {
      std::string last;
      bool loads = false;
      for (const auto& v : a.values) {
        try {
          std::vector<std::string> o1 = spec.set;
          o1.push_back(a.key + "=" + v);
          load_scene_file(o.scene_file, o1);
          loads = true;
          break;
        } catch (const InputError& e) {
          last = e.what();
        }
      }
      if (!loads)
        throw InputError(fmt::format("parallax sweep: no value of '{}' loads: {}", a.key, last));
    }
  }
  claim_out(o);
  const auto points = sweep_points(spec.axes);
  SweepResult result;
  int done_before = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto dir = point_dir(o.out, static_cast<int>(k));
    const auto record = dir / "point.json";
    if (std::filesystem::exists(record)) {
      try {
        std::ifstream in(record);
        SweepPoint p = point_of(json::parse(in));
        // A failed point (a crash, a hang, a binary that would not start) runs again.
        if (p.values == points[k] && p.status != "failed") {
          result.points.push_back(p);
          ++done_before;
          continue;
        }
      } catch (const std::exception&) {
        // A damaged record: the point runs again.
      }
    }
    SweepPoint p;
    p.index = static_cast<int>(k);
    p.values = points[k];
    const auto overrides = point_overrides(spec, points[k]);
    bool loaded = false;
    try {
      read_bounds(o, load_scene_file(o.scene_file, overrides), p);
      loaded = true;
    } catch (const InputError& e) {
      p.status = "refused";
      p.reason = e.what();
    }
    if (loaded) {
      std::vector<double> walls;
      for (int r = 0; r < o.repeat; ++r) {
        ChildRun run;
        run.scene_file = o.scene_file;
        run.solver = spec.solver;
        run.level = spec.level;
        run.dir = o.repeat == 1 ? dir / "run" : dir / fmt::format("run{}", r);
        run.overrides = overrides;
        if (spec.beyond_bounds) run.extra.push_back("--beyond-bounds");
        run.time_limit = spec.time_limit;
        int code = 0;
        const Summary s = run_child(run, &code);
        if (s.status == "interrupted" && code != 124) {
          throw InputError(fmt::format(
              "parallax sweep: point {} ({}) was interrupted ({}); the {} points finished are "
              "kept in {}: the same command continues",
              k, point_label(spec, points[k]), s.message, result.points.size(), o.out.string()));
        }
        SweepPoint trial = p;
        const auto log = run.dir.parent_path() / (run.dir.filename().string() + ".log");
        judge_run(s, code, run.dir, log, spec.time_limit, trial);
        if (r == 0) {
          p = trial;
        } else if (trial.status != p.status) {
          p.status = "failed";
          p.reason = fmt::format("repeats disagree: run 0 ended {}, run {} ended {} ({})", p.status,
                                 r, trial.status, trial.reason);
        }
        if (std::isfinite(s.wall_seconds) && s.wall_seconds > 0.0) walls.push_back(s.wall_seconds);
        if (p.status == "refused") break;
      }
      p.runs = static_cast<int>(walls.size());
      if (!walls.empty()) {
        std::sort(walls.begin(), walls.end());
        const std::size_t n = walls.size();
        p.wall_seconds = n % 2 ? walls[n / 2] : 0.5 * (walls[n / 2 - 1] + walls[n / 2]);
      }
    }
    std::filesystem::create_directories(dir);
    write_atomically(record, point_json(p).dump(2) + "\n");
    result.points.push_back(p);
    write_sweep_csv(o.out / "sweep.csv", spec, result.points);
    if (o.progress) {
      fmt::print("[{}/{}] {}: {}{}{}\n", k + 1, points.size(), point_label(spec, p.values),
                 p.status,
                 std::isfinite(p.wall_seconds) ? fmt::format(" in {:.3g} s", p.wall_seconds) : "",
                 p.reason.empty() ? "" : " (" + p.reason + ")");
      std::fflush(stdout);
    }
  }
  write_sweep_csv(o.out / "sweep.csv", spec, result.points);
  if (o.progress) {
    int count[4] = {0, 0, 0, 0};
    for (const auto& p : result.points) {
      const char* names[] = {"ok", "unstable", "refused", "failed"};
      for (int i = 0; i < 4; ++i) count[i] += p.status == names[i];
    }
    fmt::print(
        "sweep: {} points ({} from an earlier run): {} ok, {} unstable, {} refused, {} "
        "failed; {}\n",
        result.points.size(), done_before, count[0], count[1], count[2], count[3],
        (o.out / "sweep.csv").string());
  }
  if (o.figures) {
    std::vector<std::string> args{(o.out / "sweep.csv").string(), o.out.string()};
    draw_figures("sweep_figures.py", args);
  }
  return result;
}

std::vector<SweepPoint> read_sweep_points(const std::filesystem::path& out) {
  std::vector<SweepPoint> points;
  if (!std::filesystem::is_directory(out / "points")) return points;
  std::vector<std::filesystem::path> records;
  for (const auto& e : std::filesystem::directory_iterator(out / "points")) {
    if (std::filesystem::exists(e.path() / "point.json"))
      records.push_back(e.path() / "point.json");
  }
  std::sort(records.begin(), records.end());
  for (const auto& r : records) {
    std::ifstream in(r);
    points.push_back(point_of(json::parse(in)));
  }
  return points;
}

std::vector<SweepEdge> sweep_edges(const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  std::vector<std::string> rows =
      spec.axes.size() > 1 ? spec.axes[1].values : std::vector<std::string>{""};
  std::vector<SweepEdge> edges;
  const auto numeric = [](const std::string& v) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    return !v.empty() && end == v.c_str() + v.size();
  };
  for (const auto& v : spec.axes.front().values) {
    if (!numeric(v)) return edges;  // an axis of words has no edge
  }
  for (const auto& row : rows) {
    SweepEdge e;
    e.row = row;
    std::vector<const SweepPoint*> line;
    for (const auto& p : points) {
      if (spec.axes.size() == 1 || p.values[1] == row) line.push_back(&p);
    }
    std::sort(line.begin(), line.end(), [](const SweepPoint* a, const SweepPoint* b) {
      return std::stod(a->values[0]) < std::stod(b->values[0]);
    });
    for (const SweepPoint* p : line) {
      const double x = std::stod(p->values[0]);
      if (!e.first_not_ok) {
        if (p->status == "ok") {
          e.last_ok = x;
          const auto it = p->metrics.find("step_over_bound_max");
          e.last_ok_step_over_bound =
              it == p->metrics.end() ? std::nullopt : std::optional<double>(it->second);
        } else {
          e.first_not_ok = x;
        }
      }
      if (!e.first_beyond_bounds) {
        if (p->within_bounds) {
          e.last_within_bounds = x;
        } else {
          e.first_beyond_bounds = x;
        }
      }
    }
    edges.push_back(e);
  }
  return edges;
}

}  // namespace parallax
