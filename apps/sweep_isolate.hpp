#pragma once
/// \file A sweep's design stage in a child process (`sweep --isolate`, `--max-wall S`; docs/sweep.md,
/// "Faults"): fowtsim runs itself on one design stage, so that a crash (a DISCON library's
/// segmentation fault, an abort) or a run past its time ends the child, not the study.
#include <string>
#include <vector>

namespace fowt::apps {

/// This executable's path (/proc/self/exe).
std::string self_executable();

/// Runs `args` (args[0] the program) with the parent's standard output and error, waits for it,
/// and kills it (SIGKILL) after `max_wall_s` seconds (<= 0: no limit). Returns "" when it exited
/// with status 0, else why not: "crashed: signal 11 (SIGSEGV)", "timeout: stopped after --max-wall
/// 5 s", "exited with status 1".
std::string run_child(const std::vector<std::string>& args, double max_wall_s);

}  // namespace fowt::apps
