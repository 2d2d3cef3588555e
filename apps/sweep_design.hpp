#pragma once
/// \file A design of a study and its stage files (docs/sweep.md): the pieces of apps/sweep_run.hpp's
/// run that the CLI's other schedules (the MPI work queue, --isolate's child process) share with it.
/// Each finished stage is OUTPUT/designs/dNNNN_<stage>.csv: "# key HASH", "status,<names>",
/// "<status>,<values>"; a stage whose file has the key of its inputs is reused.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "apps/sweep_study.hpp"
#include "apps/sweep_summary.hpp"

namespace fowt::apps {

/// A design's stage ("linear", "time_domain") computed elsewhere (the CLI's --isolate: a child
/// process), its scratch files in `dir`: the result, or "failed: <why>" with `transient` set when
/// such a failure is not to be reused (a rerun tries the stage again).
using IsolatedStage = std::function<StageResult(const std::filesystem::path& dir, std::size_t design, const std::string& stage,
                                                bool& transient)>;

/// What the stages of every design share.
struct SweepContext {
  const StudyDefinition& st;
  std::function<void(const std::string&)> on_line;  ///< the progress lines (may be empty)
  std::filesystem::path dir;                        ///< OUTPUT/designs: one file per design and stage
  std::string stage_td;                             ///< the time-domain settings, part of its stage key
  std::string filter_text;                          ///< the filters, part of its stage key
  IsolatedStage isolated;                           ///< empty: the stages run in this process
};

/// The context of study `st` whose designs' files are in `dir`.
SweepContext make_context(const StudyDefinition& st, const std::filesystem::path& dir,
                          std::function<void(const std::string&)> on_line, IsolatedStage isolated);

/// Stages computed, reused from an earlier run, failed.
struct StageCounts {
  int computed = 0, reused = 0, failed = 0;
};

/// "d0001" for design 0.
std::string design_id(std::size_t i);

/// Design i's stages: each reused from its file when the key matches, else computed and written.
StageCounts run_design(const SweepContext& c, std::size_t i);

/// Design i's stage `stage` computed in this process, whatever its file holds ("failed: ..." for
/// an error); its .out (stages.time_domain.keep_outputs) into `out_dir`/designs.
StageResult compute_stage(const StudyDefinition& st, std::size_t i, const std::string& stage, const std::filesystem::path& out_dir);

/// A stage's result file (written whole, by rename), and read back (false: absent, or another key).
void write_result(const std::filesystem::path& p, const std::string& key, const StageResult& r);
bool read_result(const std::filesystem::path& p, const std::string& key, StageResult& r);

/// Every design's stages from their files in `dir` into `summary`; false while a design's file is
/// missing (the designs of other tasks or ranks are still running), their names in `missing`.
bool collect_summary(const StudyDefinition& st, const std::filesystem::path& dir, SweepSummary& summary,
                     std::vector<std::string>& missing);

/// A design's files (name, bytes): what travels between MPI ranks (apps/sweep_queue.hpp).
using DesignFiles = std::vector<std::pair<std::string, std::string>>;

/// Design i's stage files present in `dir`.
DesignFiles design_files(const StudyDefinition& st, const std::filesystem::path& dir, std::size_t i);

/// `files` into `dir` (whole, by rename), except those whose bytes are there already.
void put_design_files(const std::filesystem::path& dir, const DesignFiles& files);

/// The fatigue settings in the time-domain stage's key ("" without `fatigue:`).
std::string fatigue_key(const StudyDefinition& st);

/// A number as the stage files and the summary write it ("" for NaN).
std::string result_number(double v);

}  // namespace fowt::apps
