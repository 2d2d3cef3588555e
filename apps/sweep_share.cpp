// Which designs this sweep process runs, and the MPI queue's order (apps/sweep_share.hpp).
#include "apps/sweep_share.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/error.hpp"

namespace fowt::apps {

namespace {

/// An environment variable as a whole number, or `fallback` when unset; InputError when set and not a number.
long env_long(const char* name, long fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v, &end, 10);
  if (errno || *end) throw InputError(std::string("sweep: environment variable ") + name + "='" + v + "': expected a whole number");
  return x;
}

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

/// The value of a `KEY=VALUE` override of `key`, as a number (NaN when absent or not a number).
double override_value(const std::vector<std::string>& overrides, const std::string& key) {
  double x = NAN;
  for (const auto& o : overrides)
    if (o.size() > key.size() && o.compare(0, key.size(), key) == 0 && o[key.size()] == '=') {
      char* end = nullptr;
      const double v = std::strtod(o.c_str() + key.size() + 1, &end);
      x = end && *end == '\0' ? v : NAN;
    }
  return x;
}

}  // namespace

std::string SweepShare::label() const {
  if (kind == Kind::task) return "task " + std::to_string(index) + " of " + std::to_string(count);
  return "rank " + std::to_string(index) + " of " + std::to_string(count);  // one process: "rank 0 of 1", as before
}

int launcher_size() {
  for (const char* k : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (env_set(k)) return static_cast<int>(std::max(1L, env_long(k, 1)));
  return 1;
}

SweepShare sweep_share(std::size_t n_designs, int task, int tasks, bool use_rank_env, bool use_array_env) {
  SweepShare s;
  if ((task >= 0) != (tasks >= 0)) throw InputError("sweep: --task and --tasks go together (task K of N, K from 0 to N-1)");
  if (tasks >= 0) {
    if (tasks < 1 || task >= tasks)
      throw InputError("sweep: --task " + std::to_string(task) + " --tasks " + std::to_string(tasks) +
                       ": expected N >= 1 and K from 0 to N-1");
    s.kind = SweepShare::Kind::task;
    s.index = task;
    s.count = tasks;
  } else if (use_array_env && env_set("SLURM_ARRAY_TASK_ID")) {
    // A job array `--array=M-(M+N-1)` (contiguous, step 1): task ID - MIN of COUNT.
    const long id = env_long("SLURM_ARRAY_TASK_ID", 0), lo = env_long("SLURM_ARRAY_TASK_MIN", 0);
    const long n = env_long("SLURM_ARRAY_TASK_COUNT", -1);
    if (n < 1 || id - lo < 0 || id - lo >= n)
      throw InputError("sweep: a Slurm job array with SLURM_ARRAY_TASK_ID=" + std::to_string(id) + ", SLURM_ARRAY_TASK_MIN=" +
                       std::to_string(lo) + ", SLURM_ARRAY_TASK_COUNT=" + std::to_string(n) +
                       ": expected a contiguous array (--array=M-(M+N-1), no step), or give --task K --tasks N");
    s.kind = SweepShare::Kind::task;
    s.index = static_cast<int>(id - lo);
    s.count = static_cast<int>(n);
  } else if (use_rank_env && launcher_size() > 1) {
    s.kind = SweepShare::Kind::rank;
    s.count = launcher_size();
    long r = 0;
    for (const char* k : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
      if (env_set(k)) {
        r = env_long(k, 0);
        break;
      }
    s.index = static_cast<int>(std::clamp(r, 0L, static_cast<long>(s.count - 1)));
  }
  for (std::size_t i = 0; i < n_designs; ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(s.count)) == s.index) s.designs.push_back(i);
  return s;
}

std::vector<std::size_t> cost_order(const StudyDefinition& st, const std::vector<std::size_t>& designs) {
  std::vector<std::pair<double, std::size_t>> c;
  bool known = false;
  for (std::size_t i : designs) {
    const std::vector<std::string> o = design_overrides(st, i);
    double t_end = design_t_end(st, i);
    if (!std::isfinite(t_end)) t_end = override_value(o, "simulation.t_end");
    const double dt = override_value(o, "simulation.dt");
    if (std::isfinite(dt) && dt > 0.0) t_end = (std::isfinite(t_end) ? t_end : 1.0) / dt;
    known = known || std::isfinite(t_end);
    c.push_back({std::isfinite(t_end) ? t_end : -std::numeric_limits<double>::infinity(), i});
  }
  if (known) std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::size_t> order;
  for (const auto& x : c) order.push_back(x.second);
  return order;
}

}  // namespace fowt::apps
