#include "core/run.h"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <exception>

#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "core/run_header.h"
#include "core/scales.h"
#include "core/schedule.h"

namespace parallax {

namespace {

volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_signal(int sig) {
  stop_signal = sig;
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The stability guard: NaN or Inf anywhere in the diagnostics, or kinetic energy grown past the
// scene's bound, is an unstable run whose state is not worth measuring. (A solver's own
// SolverUnstable, such as a distortion bound, stops on a state that still is.)
class GuardTripped : public SolverUnstable {
 public:
  using SolverUnstable::SolverUnstable;
};

class Guard {
 public:
  Guard(const Scene& scene) : limit_(scene.time.energy_growth_limit), scale_(energy_scale(scene)) {}
  void set_initial(double e0) { reference_ = std::max(e0, scale_); }
  void check(const Diagnostics& d) const {
    if (!std::isfinite(d.kinetic_energy)) throw GuardTripped("kinetic energy is not finite");
    for (const auto& [name, value] : d.values) {
      if (std::isnan(value) || std::isinf(value)) {
        throw GuardTripped(fmt::format("{} is not finite", name));
      }
    }
    if (d.kinetic_energy > limit_ * reference_) {
      throw GuardTripped(
          fmt::format("kinetic energy {:.4g} J grew past {} times its reference "
                      "{:.4g} J (time.energy_growth_limit)",
                      d.kinetic_energy, limit_, reference_));
    }
  }

 private:
  double limit_, scale_, reference_ = 0.0;
};

struct LoopState {
  double t = 0.0;
  long step = 0, steps_before = 0;
  double wall_before = 0.0;
  // The largest step taken over the solver's stable step at that moment (1 at most unless the
  // scene goes beyond its bounds; a step cut short by an output is below 1): the metric
  // step_over_bound_max, which a sweep reads as the measured edge in the solver's own units.
  double step_over_bound_max = 0.0;
  Schedule output, checkpoint, monitor;
};

void save_checkpoint(const std::filesystem::path& dir, const Scene& scene, const Solver& solver,
                     int level, const LoopState& s, double wall) {
  Checkpoint c = Checkpoint::create(dir / "checkpoint.h5");
  c.write("run/scene_text", scene.text);
  c.write("run/scene_file", scene.file);
  c.write("run/solver", std::string(solver.name()));
  c.write("run/level", static_cast<long>(level));
  c.write("run/time", s.t);
  c.write("run/step", s.step);
  c.write("run/wall_seconds", wall);
  c.write("run/output_taken", s.output.taken());
  c.write("run/checkpoint_taken", s.checkpoint.taken());
  c.write("run/monitor_taken", s.monitor.taken());
  c.write("run/mpi_ranks", static_cast<long>(ranks()));
  c.write("run/step_over_bound_max", s.step_over_bound_max);
  solver.save(c);
  c.commit();
}

void restore_loop(const Checkpoint& c, LoopState& s) {
  s.t = c.number("run/time");
  s.step = s.steps_before = c.integer("run/step");
  s.wall_before = c.number("run/wall_seconds");
  s.output.restore(c.integer("run/output_taken"));
  s.checkpoint.restore(c.integer("run/checkpoint_taken"));
  s.monitor.restore(c.integer("run/monitor_taken"));
  // Written since the sweeps (issue 24); a checkpoint from before restarts the maximum.
  if (c.has("run/step_over_bound_max")) s.step_over_bound_max = c.number("run/step_over_bound_max");
}

std::optional<double> fixed_dt(const Scene& scene, const Resolution& level) {
  return level.dt ? level.dt : scene.time.dt;
}

// One agreement per step across ranks: stop (signal) and checkpoint-now (wall clock).
std::pair<bool, bool> agree(bool stop, bool checkpoint_now) {
  if (ranks() == 1) return {stop, checkpoint_now};
  int local[2] = {stop ? 1 : 0, checkpoint_now ? 1 : 0}, global[2] = {0, 0};
  MPI_Allreduce(local, global, 2, MPI_INT, MPI_MAX, world());
  return {global[0] != 0, global[1] != 0};
}

}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void check_startable(const Scene& scene, const Solver& solver, int level) {
  const Support support = solver.supports(scene);
  if (!support.ok) {
    throw InputError(fmt::format("{}: the {} solver does not support scene '{}': {}", scene.file,
                                 solver.name(), scene.name, support.reason));
  }
  const Resolution& resolution = scene.level(std::string(solver.name()), level);
  const Support accepted = solver.accepts(scene, resolution);
  if (!accepted.ok && !scene.beyond_bounds) {
    throw InputError(fmt::format("{}: the {} solver refuses level {}: {}", scene.file,
                                 solver.name(), level, accepted.reason));
  }
}

void check_fixed_dt(const Scene& scene, const Solver& solver, const Resolution& level) {
  const auto dt = fixed_dt(scene, level);
  if (!dt || scene.beyond_bounds) return;
  const double bound = solver.stable_dt();
  if (*dt <= bound * (1.0 + 1e-9)) return;
  std::string limits;
  for (const auto& b : solver.bounds(scene, level)) {
    limits += fmt::format("; {} {:.4g} s ({})", b.name, b.dt, b.formula);
  }
  throw InputError(
      fmt::format("{}: the time step dt = {:.4g} s exceeds the {} solver's stable step "
                  "{:.4g} s{}",
                  scene.file, *dt, solver.name(), bound, limits));
}

std::optional<std::string> run_refusal(const Scene& scene, Solver& solver, int level,
                                       double* stable_dt) {
  if (stable_dt) *stable_dt = NAN;
  try {
    check_startable(scene, solver, level);
    const Resolution& resolution = scene.level(std::string(solver.name()), level);
    if (!fixed_dt(scene, resolution)) return std::nullopt;
    solver.start(scene, resolution);
    if (stable_dt) *stable_dt = solver.stable_dt();
    check_fixed_dt(scene, solver, resolution);
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

std::filesystem::path default_run_dir(const Scene& scene, const std::string& solver, int level) {
  return std::filesystem::path("runs") / scene.name / fmt::format("{}-L{}", solver, level);
}

RestartInfo read_restart_info(const std::filesystem::path& dir) {
  const Checkpoint c = Checkpoint::open(dir / "checkpoint.h5");
  return {c.text("run/scene_text"), c.text("run/scene_file"), c.text("run/solver"),
          static_cast<int>(c.integer("run/level"))};
}

namespace {

class RunLoop {
 public:
  RunLoop(const Scene& scene, Solver& solver, const RunOptions& opt)
      : scene_(scene), solver_(solver), opt_(opt), dir_(opt.out_dir), guard_(scene) {}

  RunResult execute();

 private:
  void begin();
  void claim_directory();
  void step_once();
  void sample(bool force);
  void write_fields();
  void checkpoint();
  // `measured`: the solver's state is sound enough for its metrics (an ok run, or one the solver
  // stopped itself: a distortion bound, particles lost); not after the guard tripped.
  void finish(const std::string& status, const std::string& message, bool measured);
  // A run the solver or the guard stopped: status, and the message with step, time and why.
  void stopped(Progress& progress, const std::string& status, const std::string& why,
               bool measured);
  double wall() const { return state_.wall_before + seconds_since(start_); }

  const Scene& scene_;
  Solver& solver_;
  const RunOptions& opt_;
  std::filesystem::path dir_;
  Guard guard_;
  LoopState state_;
  std::optional<double> dt_fixed_;
  std::unique_ptr<FieldSeries> fields_;
  std::unique_ptr<MonitorLog> log_;
  Clock::time_point start_ = Clock::now(), loop_start_ = Clock::now(),
                    last_checkpoint_ = Clock::now();
  double last_dt_ = 0.0;
  double attempt_dt_ = 0.0;          // the step being taken, while the solver takes it
  double first_bound_ = 0.0;         // the solver's stable step at this run's first step
  std::size_t snapshots_taken_ = 0;  // of opt_.snapshot_times
  bool stopped_ = false;
  RunResult result_;
};

void RunLoop::begin() {
  const double end = scene_.time.end;
  state_.output = Schedule(scene_.output.interval, end);
  state_.checkpoint = Schedule(scene_.output.checkpoint_interval, end);
  state_.monitor = Schedule(scene_.monitor.interval.value_or(end / 1000.0), end);
  // Everything that can refuse the run comes before anything is written.
  const Resolution& level = scene_.level(std::string(solver_.name()), opt_.level);
  try {
    check_startable(scene_, solver_, opt_.level);
    solver_.start(scene_, level);
  } catch (const InputError& e) {
    if (!opt_.restart) throw;
    // A restart on another rank count than the checkpoint's, refused by a one-rank solver: say so.
    const auto file = dir_ / "checkpoint.h5";
    const Checkpoint c = Checkpoint::open(file);
    const long written = c.has("run/mpi_ranks") ? c.integer("run/mpi_ranks") : 0;
    throw InputError(fmt::format("restarting {} (written on {} rank{}) on {} rank{}: {}",
                                 file.string(), written, written == 1 ? "" : "s", ranks(),
                                 ranks() == 1 ? "" : "s", e.what()));
  }
  check_fixed_dt(scene_, solver_, level);
  dt_fixed_ = fixed_dt(scene_, level);
  if (!opt_.restart) claim_directory();
  if (opt_.header && is_root()) print_run_header(scene_, solver_, level, opt_.level, dir_);
  if (is_root()) std::filesystem::create_directories(dir_);
  MPI_Barrier(world());
  if (opt_.restart) {
    const Checkpoint c = Checkpoint::open(dir_ / "checkpoint.h5");
    restore_loop(c, state_);
    solver_.load(c);
  }
  // A restart has taken the snapshots up to its checkpoint (taken before it in the same step).
  while (snapshots_taken_ < opt_.snapshot_times.size() &&
         opt_.snapshot_times[snapshots_taken_] <= state_.t * (1.0 + 1e-10)) {
    ++snapshots_taken_;
  }
  if (opt_.write_fields) fields_ = std::make_unique<FieldSeries>(dir_, opt_.restart, state_.t);
  log_ = std::make_unique<MonitorLog>(dir_ / "monitor.csv", opt_.restart, state_.t);
  const Diagnostics d0 = solver_.diagnostics();
  guard_.set_initial(d0.kinetic_energy);
  if (opt_.restart) return;
  guard_.check(d0);
  sample(true);
  if (state_.output.due(0.0)) write_fields();
  // The checkpoint at t = 0 is the scheduled one: the next is an interval later (not taken, it
  // would stay the next event, and the first step would be of length zero). Taken before it is
  // written, so that a run restarted from it does not take it again.
  if (state_.checkpoint.due(0.0)) state_.checkpoint.take();
  checkpoint();
}

// The files a run writes in its directory (README, "Outputs"), and those the commands add beside.
const char* const run_files[] = {"summary.json",      "summary.json.tmp", "checkpoint.h5",
                                 "checkpoint.h5.tmp", "monitor.csv",      "fields.xdmf",
                                 "fields.xdmf.tmp",   "fields",           "samples.csv",
                                 "wake.csv",          "spectrum.csv"};

void RunLoop::claim_directory() {
  const bool finished = std::filesystem::exists(dir_ / "summary.json");
  const bool resumable = std::filesystem::exists(dir_ / "checkpoint.h5");
  if (!finished && !resumable) return;
  if (!opt_.replace_existing) {
    std::string what = "a run that can continue (checkpoint.h5)";
    if (finished) {
      what = "a finished run (summary.json)";
      try {
        const Summary s = read_summary(dir_ / "summary.json");
        what = fmt::format("a finished run (summary.json: {} {} level {}, status {}, t = {:.6g} s)",
                           s.scene, s.solver, s.level, s.status, s.time);
      } catch (const std::exception&) {
      }
    }
    throw InputError(fmt::format(
        "{}: the output directory holds {}; give --force to replace it, --restart {} to continue "
        "it, or another --out",
        dir_.string(), what, dir_.string()));
  }
  MPI_Barrier(world());  // every rank has looked before rank 0 removes
  if (is_root()) {
    for (const char* name : run_files) std::filesystem::remove_all(dir_ / name);
    // The spectra at the scene's times (spectrum_t<T>.csv).
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("spectrum_t") && name.ends_with(".csv"))
        std::filesystem::remove(entry.path());
    }
  }
  MPI_Barrier(world());
}

void RunLoop::sample(bool force) {
  if (!force && !state_.monitor.due(state_.t)) return;
  guard_.check(log_->record(scene_, solver_, state_.step, state_.t, last_dt_));
  while (state_.monitor.due(state_.t) && state_.monitor.next() < scene_.time.end)
    state_.monitor.take();
}

void RunLoop::write_fields() {
  state_.output.take();
  guard_.check(solver_.diagnostics());
  if (opt_.on_output) opt_.on_output(solver_, state_.t);
  if (!fields_) return;
  Output out = fields_->begin(state_.t, state_.step);
  solver_.write(out);
  fields_->commit(out);
}

void RunLoop::checkpoint() {
  log_->flush();
  save_checkpoint(dir_, scene_, solver_, opt_.level, state_, wall());
  last_checkpoint_ = Clock::now();
}

void RunLoop::step_once() {
  const double bound = solver_.stable_dt();
  if (!(bound > 0.0) || !std::isfinite(bound)) {
    throw SolverUnstable(
        fmt::format("the stable time step is {} (the velocity is not finite or "
                    "has blown up)",
                    bound));
  }
  // A stable step that collapses (the velocity growing without bound between monitor rows, which
  // then come no more) stops the run instead of creeping on: below 1e-9 of the first step's bound
  // (or of a tenth of the run, when the start sets no finite scale).
  if (first_bound_ == 0.0) first_bound_ = std::min(bound, 0.1 * scene_.time.end);
  if (bound < 1e-9 * first_bound_) {
    throw SolverUnstable(
        fmt::format("the stable time step fell to {:.3g} s, below 1e-9 of the first step's "
                    "{:.3g} s: the flow has blown up",
                    bound, first_bound_));
  }
  if (dt_fixed_ && *dt_fixed_ > bound * (1.0 + 1e-6) && !scene_.beyond_bounds) {
    throw SolverUnstable(
        fmt::format("the fixed time step {:.4g} s now exceeds the stable step "
                    "{:.4g} s",
                    *dt_fixed_, bound));
  }
  double event = std::min(state_.output.next(), scene_.time.end);
  if (scene_.output.checkpoint_interval) event = std::min(event, state_.checkpoint.next());
  if (snapshots_taken_ < opt_.snapshot_times.size()) {
    event = std::min(event, opt_.snapshot_times[snapshots_taken_]);
  }
  const double dt = step_to_event(state_.t, dt_fixed_.value_or(bound), event);
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    // An event behind the clock or not taken: a fault of this loop, never a step to take.
    throw std::logic_error(fmt::format(
        "run loop: step {} from t = {:.17g} s would have length {} (next output {:.17g} s, "
        "checkpoint {:.17g} s, end {:.17g} s)",
        state_.step + 1, state_.t, dt, state_.output.next(), state_.checkpoint.next(),
        scene_.time.end));
  }
  state_.step_over_bound_max = std::max(state_.step_over_bound_max, dt / bound);
  attempt_dt_ = dt;
  solver_.advance(dt);
  attempt_dt_ = 0.0;
  last_dt_ = dt;
  state_.t += dt;
  ++state_.step;
  if (std::abs(state_.t - event) <= 1e-10 * std::max(1.0, std::abs(event))) state_.t = event;
}

void RunLoop::finish(const std::string& status, const std::string& message, bool measured) {
  Summary& s = result_.summary;
  s.scene = scene_.name;
  s.scene_file = scene_.file;
  s.solver = std::string(solver_.name());
  s.level = opt_.level;
  s.resolution = solver_.resolution();
  s.steps = state_.step;
  s.time = state_.t;
  s.end_time = scene_.time.end;
  s.wall_seconds = wall();
  s.peak_memory_mb = sum_all(peak_memory_mb());
  s.threads = omp_get_max_threads();
  s.mpi_ranks = ranks();
  s.status = status;
  s.message = message;
  s.groups = run_groups(scene_);
  if (measured) {
    s.metrics = solver_.metrics();
    if (opt_.run_metrics) {
      for (const auto& [k, v] : opt_.run_metrics(scene_, solver_, *log_)) s.metrics[k] = v;
    }
    if (state_.step > 0) s.metrics["step_over_bound_max"] = state_.step_over_bound_max;
    const double loop_seconds = seconds_since(loop_start_);
    const long steps = state_.step - state_.steps_before;
    if (loop_seconds > 0 && steps > 0) {
      s.metrics[s.resolution.unit + "_steps_per_second"] =
          static_cast<double>(s.resolution.unknowns) * steps / loop_seconds;
    }
    // A stopped run keeps only its finite metrics.
    if (status != "ok")
      std::erase_if(s.metrics, [](const auto& m) { return !std::isfinite(m.second); });
    s.errors = reference_errors(s.metrics, scene_.reference.values);
  }
  if (log_) log_->flush();
  if (is_root()) write_summary(dir_ / "summary.json", s);
  result_.exit_code = status == "ok" || status == "stopped" ? 0 : 2;
  result_.dir = dir_;
}

void RunLoop::stopped(Progress& progress, const std::string& status, const std::string& why,
                      bool measured) {
  progress.finish(status);
  // A stop inside a step names the step and its interval: the solver's reason may give a time
  // inside it or at its end, while the loop's time (and the summary's) is the last completed step.
  const std::string where =
      attempt_dt_ > 0.0 ? fmt::format("step {} (from t = {:.6g} s to {:.6g} s, not completed)",
                                      state_.step + 1, state_.t, state_.t + attempt_dt_)
                        : fmt::format("after step {} (t = {:.6g} s)", state_.step, state_.t);
  finish(status,
         fmt::format("{}: {}; the last good state is the checkpoint and fields written before",
                     where, why),
         measured);
}

RunResult RunLoop::execute() {
  begin();
  Progress progress(state_.t, scene_.time.end, opt_.progress && is_root());
  const double end = scene_.time.end;
  try {
    loop_start_ = Clock::now();
    while (state_.t < end * (1.0 - 1e-12)) {
      step_once();
      progress.update(state_.step, state_.t, last_dt_);
      sample(false);
      if (state_.output.due(state_.t)) write_fields();
      while (snapshots_taken_ < opt_.snapshot_times.size() &&
             state_.t >= opt_.snapshot_times[snapshots_taken_] * (1.0 - 1e-10)) {
        if (opt_.on_snapshot) opt_.on_snapshot(solver_, state_.t);
        ++snapshots_taken_;
      }
      const bool scheduled = scene_.output.checkpoint_interval && state_.checkpoint.due(state_.t);
      if (scheduled) state_.checkpoint.take();
      const bool halt =
          stop_signal != 0 || (opt_.stop_after_steps && state_.step >= *opt_.stop_after_steps);
      const bool wall_due = seconds_since(last_checkpoint_) > scene_.output.checkpoint_wall_seconds;
      const auto [stop, wall_now] = agree(halt, wall_due);
      if (scheduled || wall_now || stop) checkpoint();
      if (stop) {
        stopped_ = true;
        break;
      }
    }
    if (stopped_) {
      // A signal interrupts the run (exit 2); --stop-after-steps is a stop that was asked for, an
      // ok end of the command (exit 0) with status "stopped". Both continue from the checkpoint.
      const bool signalled = stop_signal != 0;
      progress.finish(signalled ? "interrupted" : "stopped");
      const std::string why = signalled
                                  ? fmt::format("interrupted by signal {}", int(stop_signal))
                                  : fmt::format("stopped after step {} as asked", state_.step);
      finish(signalled ? "interrupted" : "stopped",
             fmt::format("{} at t = {:.6g} s; checkpoint written, continue with "
                         "`parallax run --restart {}`",
                         why, state_.t, dir_.string()),
             false);
      return result_;
    }
    sample(true);
    checkpoint();
    progress.finish("done");
    finish("ok", "", true);
  } catch (const SolverUnstable& e) {
    const bool measured = dynamic_cast<const GuardTripped*>(&e) == nullptr;
    stopped(progress, "unstable", e.what(), measured);
  } catch (const SolverFailure& e) {
    // A solve that fails on a step taken beyond the solver's bound (--beyond-bounds, a sweep
    // mapping where the scheme breaks) is how the instability shows there, not a fault: unstable.
    // Within the bound it stays a failure.
    if (scene_.beyond_bounds && state_.step_over_bound_max > 1.0 + 1e-6) {
      stopped(progress, "unstable",
              fmt::format("{} (beyond the solver's bound: a step {:.3g} times its stable step)",
                          e.what(), state_.step_over_bound_max),
              false);
    } else {
      stopped(progress, "failed", e.what(), false);
    }
  } catch (const std::exception& e) {
    // Anything else (a write that failed, a fault of ours): the run ends failed with the reason in
    // its summary, if one can still be written; if not (a full disk), the first error goes up.
    const std::exception_ptr first = std::current_exception();
    try {
      stopped(progress, "failed", e.what(), false);
    } catch (const std::exception&) {
      std::rethrow_exception(first);
    }
  }
  return result_;
}

}  // namespace

RunResult run(const Scene& scene, Solver& solver, const RunOptions& options) {
  RunLoop loop(scene, solver, options);
  return loop.execute();
}

}  // namespace parallax
