#pragma once
/// The batch scripts of `gvins montecarlo --engine slurm` (doc/slurm.md), as pure text: a job array whose task I
/// runs a fixed chunk of the study's seeds (`gvins montecarlo --task DIR --array-chunk K --task-index I`: the
/// local engine over that chunk, so each seed is still the `--worker` entry point in a process of its own, with
/// the same crash and time-limit records), and an aggregation job (`gvins montecarlo --aggregate DIR`) that
/// Slurm starts after any end of the array. Task I always means the same seeds for a given chunk size, so a
/// resubmission names only the tasks whose seeds are missing.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gvins/tools/montecarlo/study.h"

namespace gvins::tools::montecarlo {

/// What the user asks of Slurm; everything here lands in the scripts (DIR/slurm/*.sbatch) so they can be read.
struct SlurmOptions {
  std::string program;                   ///< absolute path of the gvins program the tasks run (the one that submits)
  std::string partition;                 ///< --partition (empty: the cluster's default partition)
  std::string time;                      ///< --time of each job, in Slurm's format (empty: the partition's default)
  uint64_t array_chunk = 1;              ///< seeds per array task, run one after the other (cpus_per_task at a time)
  int cpus_per_task = 1;                 ///< --cpus-per-task; a task runs that many seeds at once
  std::string mem;                       ///< --mem of each job (empty: the cluster's default)
  std::vector<std::string> sbatch_args;  ///< extra sbatch options, one word each (--account=x, --qos=y)
  std::string render_cache;   ///< GVINS_RENDER_CACHE of the tasks (absolute; empty: the study's DIR/render_cache)
  std::string slurm_bin;      ///< folder of the Slurm commands, given to the aggregation job (empty: PATH)
  bool retry_failed = false;  ///< the tasks rerun seeds recorded as failures (--retry-failed)
  bool plots = true;          ///< the aggregation job draws the plots

  /// InputError (source "command line") for values that cannot go into a script: chunk 0, CPUs outside
  /// 1..1024, a value with white space, a quote or a newline, an extra argument that is not an option.
  void validate() const;
};

/// Number of array tasks of the study for `chunk` seeds per task.
uint64_t taskCount(const StudySettings& study, uint64_t chunk);

/// The seeds (first, last; inclusive) of task `index`: first_seed + index·chunk onwards, at most last_seed.
/// InputError when the study has no such task.
std::pair<uint64_t, uint64_t> taskSeeds(const StudySettings& study, uint64_t chunk, uint64_t index);

/// The tasks (sorted, unique) that hold at least one of `seeds` (seeds of the study).
std::vector<uint64_t> tasksOfSeeds(const StudySettings& study, uint64_t chunk, const std::vector<uint64_t>& seeds);

/// Slurm's --array list of `indices` (sorted, unique): runs of consecutive numbers as A-B, "0-3,7,9-10".
std::string arraySpec(const std::vector<uint64_t>& indices);
/// The indices of such a list, also as Slurm prints it: "3", "2-5", "[2-5]", "1,3-4", "2-9%4" (the % limit
/// dropped). Empty for a malformed list or a range of more than a million tasks.
std::vector<uint64_t> parseArraySpec(std::string spec);

/// The files of a study's Slurm side: DIR/slurm, the scripts of submission `n`, the task logs.
std::string slurmDir(const std::string& dir);
std::string arrayScriptPath(const std::string& dir, int submission);
std::string aggregateScriptPath(const std::string& dir, int submission);
/// Slurm's log of array task `index` of job `array_job` (DIR/slurm/logs/task_<job>_<index>.log).
std::string taskLogPath(const std::string& dir, const std::string& array_job, uint64_t index);

/// The job array script of submission `n`: tasks `indices`, each running its chunk of the study in `dir`.
std::string arrayScript(const std::string& dir, int submission, const StudySettings& study,
                        const std::vector<uint64_t>& indices, const SlurmOptions& o);

/// The aggregation script of submission `n`, started after any end of `array_job` (afterany: failed seeds are
/// reported, not hidden).
std::string aggregateScript(const std::string& dir, int submission, const std::string& array_job,
                            const SlurmOptions& o);

}  // namespace gvins::tools::montecarlo
