#include "validation/child_run.h"

#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "core/errors.h"
#include "core/parallel.h"

namespace parallax {

std::string shell_quote(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                          "-_./=,:") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out.append("'\\''");
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}

namespace {

std::string arguments(const ChildRun& r) {
  std::string cmd = fmt::format("run {} --solver {} --level {} --out {}", shell_quote(r.scene_file),
                                r.solver, r.level, shell_quote(r.dir.string()));
  for (const auto& s : r.overrides) cmd += " --set " + shell_quote(s);
  for (const auto& e : r.extra) cmd += " " + e;
  return cmd;
}

}  // namespace

std::string mpirun_prefix(int ranks) {
  std::string unset;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    for (const char* prefix : {"OMPI_", "PMIX_", "OPAL_"}) {
      if (name.rfind(prefix, 0) == 0) unset += " -u " + shell_quote(name);
    }
  }
  return fmt::format("env{} mpirun -n {} --oversubscribe{} ", unset, ranks,
                     geteuid() == 0 ? " --allow-run-as-root" : "");
}

std::string run_command(const ChildRun& r) {
  return (r.ranks > 1 ? fmt::format("mpirun -n {} ", r.ranks) : "") + "parallax " + arguments(r);
}

Summary run_child(const ChildRun& r, int* exit_code) {
  if (ranks() > 1) {
    throw InputError(fmt::format(
        "{}: parallax bench and report start each run as a process of their own and do not run "
        "under mpirun ({} ranks here); start them without it (bench --ranks N runs each level on "
        "N ranks)",
        r.scene_file, ranks()));
  }
  // This very binary, through /proc/<pid>/exe: a rebuild that replaces the file during a long
  // sweep or report leaves the runs still to come on the binary that started (the path in
  // /proc/self/exe then reads "... (deleted)" and would not start at all).
  const std::filesystem::path self = fmt::format("/proc/{}/exe", getpid());
  const auto log = r.dir.parent_path() / (r.dir.filename().string() + ".log");
  // Each run into a fresh directory of its own (bench/<scene>/<solver>-L<level>/r<k>, report/runs/
  // ...): what an earlier bench or report left there goes, so that no stale file is read as new.
  std::filesystem::remove_all(r.dir);
  std::filesystem::create_directories(r.dir);
  const std::string limit =
      r.time_limit > 0.0 ? fmt::format("timeout -k 10 {:.0f} ", std::ceil(r.time_limit)) : "";
  const std::string cmd =
      fmt::format("{}{}{} {} --quiet > {} 2>&1", limit, r.ranks > 1 ? mpirun_prefix(r.ranks) : "",
                  shell_quote(self.string()), arguments(r), shell_quote(log.string()));
  // The child's own summary.json says how it ended; a missing one is reported below.
  const int status = std::system(cmd.c_str());
  if (status == -1) throw std::runtime_error("cannot start " + self.string());
  if (exit_code) {
    *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  if (!std::filesystem::exists(r.dir / "summary.json")) {
    Summary s;
    s.scene_file = r.scene_file, s.solver = r.solver, s.level = r.level;
    s.status = "failed";
    s.message = "the run wrote no summary.json; see " + log.string();
    return s;
  }
  return read_summary(r.dir / "summary.json");
}

}  // namespace parallax
