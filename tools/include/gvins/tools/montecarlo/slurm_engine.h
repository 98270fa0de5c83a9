#pragma once
/// The Slurm engine of `gvins montecarlo` (doc/slurm.md): writes the study's batch scripts into DIR/slurm,
/// submits a job array of the seeds that have no result and an aggregation job after it, records each
/// submission, waits for it on request, and lists what Slurm says of the tasks (DIR/slurm/status.md). The seeds
/// themselves run as they do under the local engine (the `--worker` entry point, one process per seed), and the
/// aggregation is `--aggregate DIR`: summary.json is the same bytes as a local run of the same seeds.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gvins/tools/montecarlo/aggregate.h"
#include "gvins/tools/montecarlo/slurm_client.h"
#include "gvins/tools/montecarlo/slurm_scripts.h"
#include "gvins/tools/montecarlo/study.h"

namespace gvins::tools::montecarlo {

/// One submission of a study (a line of DIR/slurm/submissions.tsv).
struct SlurmSubmission {
  int number = 0;               ///< 1, 2, ... in the order they were made
  std::string array_job;        ///< Slurm job id of the array
  std::string aggregate_job;    ///< Slurm job id of the aggregation job
  uint64_t array_chunk = 1;     ///< seeds per task of this submission
  std::vector<uint64_t> tasks;  ///< the array's task indices
};

/// DIR/slurm/submissions.tsv, oldest first (empty when the study was never submitted). InputError for a bad line.
std::vector<SlurmSubmission> readSubmissions(const std::string& dir);

/// Refuses (InputError) while a recorded submission of the study is still queued or running: a second one
/// would run the same seeds twice.
void checkNoQueuedJobs(const std::string& dir, const SlurmClient& client);

/// What `submitStudy` did.
struct SlurmSubmitOutcome {
  bool submitted = false;  ///< false: dry run, or nothing to run
  SlurmSubmission submission;
};

/// Writes the scripts of the next submission for `todo` (sorted seeds of the study in `dir`, whose study.json is
/// written) and submits them: the array, then the aggregation job after it; records the submission and prints
/// the job ids. `dry_run`: prints the scripts and the sbatch commands, writes and submits nothing.
SlurmSubmitOutcome submitStudy(const std::string& dir, const StudySettings& study, const std::vector<uint64_t>& todo,
                               const SlurmOptions& options, const SlurmClient& client, bool dry_run);

/// Waits until the aggregation job of `s` has ended (squeue), at most `timeout_s` (0: no limit). Returns false at
/// the time limit (the jobs go on). InputError when squeue cannot be run.
bool waitForSubmission(const SlurmSubmission& s, const SlurmClient& client, double timeout_s);

/// Asks Slurm for the state of every task of the study's submissions, keeps what Slurm no longer knows from the
/// previous listing (DIR/slurm/task_states.tsv), and writes DIR/slurm/status.md: the submissions, the tasks that
/// did not complete with their Slurm state and log, and the seeds that are not ok or missing with the task that
/// ran them last and its state. Returns the text. A study never submitted gets nothing (returns "").
std::string writeSlurmStatus(const std::string& dir, const StudySummary& summary, const SlurmClient& client);

/// The entry point of array task `index` (`gvins montecarlo --task DIR --array-chunk K --task-index I --jobs J`):
/// runs the task's seeds that have no result (with `retry_failed`, also those recorded as failures) through the
/// local engine, `jobs` at a time, each seed the `--worker` entry point in a process of its own with the study's
/// per-seed time limit, crash and timeout records as in a local study. No study lock (the tasks of an array run
/// side by side; each writes only its own seeds' files). Returns 0 when every seed of the task has a result,
/// 128 + signal when stopped (Slurm's time limit or scancel: SIGTERM). InputError for a bad study or index.
int runSlurmTask(const std::string& dir, uint64_t chunk, uint64_t index, int jobs, bool retry_failed);

}  // namespace gvins::tools::montecarlo
