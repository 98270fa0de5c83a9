#pragma once
/// The Slurm commands the slurm engine runs (sbatch, squeue, sacct, scontrol, scancel), each as a child process
/// with its output captured and a time limit, so a hung controller cannot hang `gvins montecarlo`. The commands
/// are looked up in a given folder (`--slurm-bin DIR`, `$GVINS_SLURM_BIN`) or on PATH.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gvins::tools::montecarlo {

/// How Slurm says a job or an array task ended (or that it has not).
struct SlurmJobState {
  std::string state;      ///< COMPLETED, FAILED, TIMEOUT, CANCELLED, OUT_OF_MEMORY, NODE_FAIL, PENDING, RUNNING...
  std::string exit_code;  ///< "code:signal" as Slurm prints it ("" when unknown)
  std::string source;     ///< "sacct" or "scontrol"

  bool operator==(const SlurmJobState&) const = default;
};

/// True for the states of a job that has ended (anything but pending, running, configuring, completing,
/// suspended, requeued, resizing, stopped).
bool isEndedState(const std::string& state);

class SlurmClient {
 public:
  /// `bin_dir`: the folder of the Slurm commands; empty: $GVINS_SLURM_BIN, else PATH.
  explicit SlurmClient(const std::string& bin_dir);

  /// Where `command` is ("" when not found).
  std::string find(const std::string& command) const;

  /// sbatch --parsable SCRIPT; returns the job id. InputError (exit code 2 in the command) when sbatch is
  /// missing or refuses the script, with what sbatch said.
  std::string submit(const std::string& script) const;

  /// The ids among `job_ids` that Slurm still lists as not ended (squeue). nullopt when squeue is missing or
  /// fails (the queue cannot be read).
  std::optional<std::vector<std::string>> unfinished(const std::vector<std::string>& job_ids) const;

  /// The state of one job (not an array): squeue, then sacct, then scontrol. nullopt when none knows it.
  std::optional<SlurmJobState> jobState(const std::string& job_id) const;

  /// The state of each task of an array job, by task index: sacct when the cluster keeps accounting, else
  /// scontrol (which lists a job for MinJobAge, 300 s by default, after it ends). Empty when neither knows it.
  std::map<uint64_t, SlurmJobState> taskStates(const std::string& array_job) const;

  /// scancel JOB (errors ignored: used to withdraw an array whose aggregation job was refused).
  void cancel(const std::string& job_id) const;

  /// Describes where the commands were looked for (for error messages).
  std::string searchedWhere() const;

 private:
  std::string bin_dir_;
};

/// Parses `scontrol show job -o` output (one job per line) into array task states; ranges of a pending array
/// ("ArrayTaskId=2-5") give each index. Lines of other jobs are ignored.
std::map<uint64_t, SlurmJobState> parseScontrolTasks(const std::string& text, const std::string& array_job);

/// Parses `sacct -n -P -X --format=JobID,State,ExitCode` output ("12_3|COMPLETED|0:0", "12_[4-6]|PENDING|0:0").
std::map<uint64_t, SlurmJobState> parseSacctTasks(const std::string& text, const std::string& array_job);

}  // namespace gvins::tools::montecarlo
