#include "gvins/tools/montecarlo/slurm_engine.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/tools/montecarlo/local_engine.h"
#include "gvins/tools/output_files.h"

namespace gvins::tools::montecarlo {

namespace fs = std::filesystem;

namespace {

std::string submissionsFile(const std::string& dir) { return slurmDir(dir) + "/submissions.tsv"; }
std::string taskStatesFile(const std::string& dir) { return slurmDir(dir) + "/task_states.tsv"; }

constexpr const char* kSubmissionsHeader = "# submission\tarray_job\taggregate_job\tarray_chunk\ttasks\n";
constexpr const char* kTaskStatesHeader = "# array_job\ttask\tstate\texit_code\tsource\n";

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> v;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, '\t')) v.push_back(f);
  return v;
}

void writeScript(const std::string& path, const std::string& text) {
  writeTextFileAtomically(path, text);
  if (chmod(path.c_str(), 0755) != 0) throw InputError(path, 0, "", "cannot make the script executable");
}

/// Keyed by (array job, task).
using TaskStates = std::map<std::pair<std::string, uint64_t>, SlurmJobState>;

TaskStates readTaskStates(const std::string& dir) {
  TaskStates t;
  std::stringstream ss(readText(taskStatesFile(dir)));
  std::string line;
  while (std::getline(ss, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = splitTabs(line);
    const std::optional<uint64_t> task = f.size() >= 5 ? sim::parseSeed(f[1]) : std::nullopt;
    if (task) t[{f[0], *task}] = SlurmJobState{f[2], f[3], f[4]};
  }
  return t;
}

std::string seedsText(const std::pair<uint64_t, uint64_t>& s) {
  return s.first == s.second ? std::to_string(s.first) : std::to_string(s.first) + ":" + std::to_string(s.second);
}

}  // namespace

std::vector<SlurmSubmission> readSubmissions(const std::string& dir) {
  std::vector<SlurmSubmission> subs;
  const std::string file = submissionsFile(dir);
  std::error_code ec;
  if (!fs::exists(file, ec)) return subs;
  std::stringstream ss(readText(file));
  std::string line;
  int line_no = 0;
  while (std::getline(ss, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = splitTabs(line);
    SlurmSubmission s;
    const std::optional<uint64_t> n = f.size() == 5 ? sim::parseSeed(f[0]) : std::nullopt;
    const std::optional<uint64_t> chunk = f.size() == 5 ? sim::parseSeed(f[3]) : std::nullopt;
    if (!n || !chunk || *chunk == 0 || f[1].empty()) {
      throw InputError(file, line_no, "", "expected: submission, array job, aggregation job, chunk, tasks (tabs)");
    }
    s.number = static_cast<int>(*n);
    s.array_job = f[1];
    s.aggregate_job = f[2];
    s.array_chunk = *chunk;
    s.tasks = parseArraySpec(f[4]);
    if (s.tasks.empty()) throw InputError(file, line_no, "tasks", "expected an index list like 0-3,7");
    subs.push_back(s);
  }
  return subs;
}

void checkNoQueuedJobs(const std::string& dir, const SlurmClient& client) {
  const std::vector<SlurmSubmission> subs = readSubmissions(dir);
  if (subs.empty()) return;
  std::vector<std::string> ids;
  for (const SlurmSubmission& s : subs) {
    ids.push_back(s.array_job);
    if (!s.aggregate_job.empty()) ids.push_back(s.aggregate_job);
  }
  const std::optional<std::vector<std::string>> left = client.unfinished(ids);
  if (!left) {
    throw InputError(dir, 0, "",
                     "cannot read the Slurm queue (squeue not found " + client.searchedWhere() +
                         ", or it failed): the study's earlier jobs may still be running");
  }
  if (!left->empty()) {
    std::string list;
    for (const std::string& id : *left) list += (list.empty() ? "" : ",") + id;
    throw InputError(dir, 0, "",
                     "the study's Slurm jobs " + list + " are still queued or running: wait for them (squeue -j " +
                         list + "), or scancel them, before submitting again");
  }
}

SlurmSubmitOutcome submitStudy(const std::string& dir, const StudySettings& study, const std::vector<uint64_t>& todo,
                               const SlurmOptions& o, const SlurmClient& client, bool dry_run) {
  SlurmSubmitOutcome out;
  const std::vector<SlurmSubmission> before = readSubmissions(dir);
  SlurmSubmission& s = out.submission;
  s.number = before.empty() ? 1 : before.back().number + 1;
  s.array_chunk = o.array_chunk;
  s.tasks = tasksOfSeeds(study, o.array_chunk, todo);
  if (s.tasks.empty()) return out;
  const std::string array_text = arrayScript(dir, s.number, study, s.tasks, o);
  const std::string array_path = arrayScriptPath(dir, s.number);
  const std::string aggregate_path = aggregateScriptPath(dir, s.number);
  auto plural = [](uint64_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); };
  std::printf("gvins montecarlo: %s to run in %s (%s per task, %s each): --array=%s\n",
              plural(todo.size(), "seed").c_str(), plural(s.tasks.size(), "array task").c_str(),
              plural(o.array_chunk, "seed").c_str(), plural(static_cast<uint64_t>(o.cpus_per_task), "CPU").c_str(),
              arraySpec(s.tasks).c_str());
  if (dry_run) {
    std::printf("dry run: nothing written, nothing submitted. The scripts would be:\n\n==> %s <==\n%s\n",
                array_path.c_str(), array_text.c_str());
    std::printf("==> %s <==\n%s\n", aggregate_path.c_str(), aggregateScript(dir, s.number, "ARRAY_JOB_ID", o).c_str());
    std::printf("submitted as: sbatch --parsable %s, then sbatch --parsable %s (with the array's job id)\n",
                array_path.c_str(), aggregate_path.c_str());
    std::fflush(stdout);
    return out;
  }
  std::error_code ec;
  fs::create_directories(slurmDir(dir) + "/logs", ec);
  if (ec) throw InputError(slurmDir(dir), 0, "", "cannot create the folder: " + ec.message());
  writeScript(array_path, array_text);
  try {
    s.array_job = client.submit(array_path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find("Invalid job array specification") == std::string::npos) throw;
    throw InputError(what + " (task indices up to " + std::to_string(s.tasks.back()) +
                     ": more than the cluster's MaxArraySize allows? scontrol show config | grep MaxArraySize; "
                     "fewer tasks with a larger --array-chunk)");
  }
  try {
    writeScript(aggregate_path, aggregateScript(dir, s.number, s.array_job, o));
    s.aggregate_job = client.submit(aggregate_path);
  } catch (const InputError&) {
    client.cancel(s.array_job);  // an array nobody aggregates would finish unnoticed: withdraw it
    std::fprintf(stderr, "gvins montecarlo: array job %s cancelled: its aggregation job was not submitted\n",
                 s.array_job.c_str());
    throw;
  }
  // Recorded before anything else can fail, so a resubmission finds these jobs in the queue.
  std::string text = readText(submissionsFile(dir));
  if (text.empty()) text = kSubmissionsHeader;
  text += std::to_string(s.number) + "\t" + s.array_job + "\t" + s.aggregate_job + "\t" +
          std::to_string(s.array_chunk) + "\t" + arraySpec(s.tasks) + "\n";
  writeTextFileAtomically(submissionsFile(dir), text);
  out.submitted = true;
  std::printf("submitted: array job %s (tasks %s), aggregation job %s (after any end of %s)\n", s.array_job.c_str(),
              arraySpec(s.tasks).c_str(), s.aggregate_job.c_str(), s.array_job.c_str());
  std::printf("follow it: squeue -j %s,%s; task logs in %s/logs; the summary in %s/summary.md when job %s ends\n",
              s.array_job.c_str(), s.aggregate_job.c_str(), slurmDir(dir).c_str(), dir.c_str(),
              s.aggregate_job.c_str());
  std::fflush(stdout);
  return out;
}

bool waitForSubmission(const SlurmSubmission& s, const SlurmClient& client, double timeout_s) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const std::optional<std::vector<std::string>> left = client.unfinished({s.array_job, s.aggregate_job});
    if (!left) {
      throw InputError("squeue", 0, "",
                       "cannot read the Slurm queue (squeue not found " + client.searchedWhere() +
                           ", or it failed) to wait for job " + s.aggregate_job);
    }
    if (left->empty()) return true;
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (timeout_s > 0.0 && waited >= timeout_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

std::string writeSlurmStatus(const std::string& dir, const StudySummary& summary, const SlurmClient& client) {
  const std::vector<SlurmSubmission> subs = readSubmissions(dir);
  if (subs.empty()) return "";
  TaskStates states = readTaskStates(dir);
  std::map<std::string, SlurmJobState> aggregate_states;
  for (const SlurmSubmission& s : subs) {
    bool all_ended = true;
    for (uint64_t t : s.tasks) {
      const auto it = states.find({s.array_job, t});
      all_ended = all_ended && it != states.end() && isEndedState(it->second.state);
    }
    if (!all_ended) {
      for (const auto& [t, st] : client.taskStates(s.array_job)) states[{s.array_job, t}] = st;
    }
    const char* this_job = std::getenv("SLURM_JOB_ID");
    if (this_job && s.aggregate_job == this_job) {
      // Written by the aggregation job itself: Slurm would say RUNNING.
      aggregate_states[s.aggregate_job] = SlurmJobState{"running (this listing is its work)", "", ""};
    } else if (const std::optional<SlurmJobState> a = client.jobState(s.aggregate_job)) {
      aggregate_states[s.aggregate_job] = *a;
    }
  }
  std::string tsv = kTaskStatesHeader;
  for (const auto& [key, st] : states) {
    tsv +=
        key.first + "\t" + std::to_string(key.second) + "\t" + st.state + "\t" + st.exit_code + "\t" + st.source + "\n";
  }
  writeTextFileAtomically(taskStatesFile(dir), tsv);

  auto stateOf = [&](const std::string& job, uint64_t task) {
    const auto it = states.find({job, task});
    return it == states.end() ? SlurmJobState{"unknown", "", ""} : it->second;
  };
  auto rel = [&](const std::string& path) { return fs::path(path).lexically_relative(dir).string(); };

  std::string m = "# Slurm jobs of the study\n\n";
  m += "| submission | array job | tasks | seeds per task | aggregation job | its state |\n"
       "|---:|---|---|---:|---|---|\n";
  for (const SlurmSubmission& s : subs) {
    const auto a = aggregate_states.find(s.aggregate_job);
    m += "| " + std::to_string(s.number) + " | " + s.array_job + " | " + arraySpec(s.tasks) + " | " +
         std::to_string(s.array_chunk) + " | " + s.aggregate_job + " | " +
         (a == aggregate_states.end()
              ? std::string("unknown")
              : a->second.state + (a->second.exit_code.empty() ? "" : " " + a->second.exit_code)) +
         " |\n";
  }
  m += "\nState of each task from sacct, or from scontrol when the cluster keeps no accounting (scontrol forgets a "
       "job MinJobAge after it ends; the states seen last are kept in slurm/task_states.tsv).\n\n";

  // Seeds that are not ok or have no result: a task that did not complete matters while it holds one.
  std::set<uint64_t> bad_seeds(summary.missing.begin(), summary.missing.end());
  for (const auto& [seed, r] : summary.results) {
    if (r.status != SeedStatus::kOk) bad_seeds.insert(seed);
  }
  m += "## Tasks that did not complete\n\n";
  std::string rows;
  int rerun = 0;
  for (const SlurmSubmission& s : subs) {
    for (uint64_t t : s.tasks) {
      const SlurmJobState st = stateOf(s.array_job, t);
      if (st.state == "COMPLETED") continue;
      const auto seeds = taskSeeds(summary.study, s.array_chunk, t);
      const auto it = bad_seeds.lower_bound(seeds.first);
      if (it == bad_seeds.end() || *it > seeds.second) {
        ++rerun;  // its seeds have all been run since, by a later submission
        continue;
      }
      rows += "| " + s.array_job + "_" + std::to_string(t) + " | " + seedsText(seeds) + " | " + st.state + " | " +
              st.exit_code + " | " + rel(taskLogPath(dir, s.array_job, t)) + " |\n";
    }
  }
  m += rows.empty() ? "None holds a seed that is missing or not ok.\n"
                    : "| task | seeds | Slurm state | exit code | task log |\n|---|---|---|---|---|\n" + rows;
  if (rerun > 0) {
    m += std::to_string(rerun) +
         " more did not complete, but their seeds have all been run since (slurm/task_states.tsv).\n";
  }
  m += "\n";

  m += "## Seeds not ok or missing\n\n";
  std::vector<std::pair<uint64_t, std::string>> bad;
  for (const auto& [seed, r] : summary.results) {
    if (r.status != SeedStatus::kOk) bad.push_back({seed, toString(r.status)});
  }
  for (uint64_t seed : summary.missing) bad.push_back({seed, "missing"});
  std::sort(bad.begin(), bad.end());
  if (bad.empty()) {
    m += "None.\n";
  } else {
    m += "| seed | status | last task | its Slurm state | seed log | task log |\n|---:|---|---|---|---|---|\n";
    for (const auto& [seed, status] : bad) {
      std::string task = "–", state = "–", task_log = "–";
      for (auto it = subs.rbegin(); it != subs.rend(); ++it) {  // the newest submission that ran the seed
        const uint64_t t = (seed - summary.study.first_seed) / it->array_chunk;
        if (std::find(it->tasks.begin(), it->tasks.end(), t) == it->tasks.end()) continue;
        task = it->array_job + "_" + std::to_string(t);
        const SlurmJobState st = stateOf(it->array_job, t);
        state = st.state + (st.exit_code.empty() ? "" : " " + st.exit_code);
        task_log = rel(taskLogPath(dir, it->array_job, t));
        break;
      }
      m += "| " + std::to_string(seed) + " | " + status + " | " + task + " | " + state + " | " +
           rel(seedLogPath(dir, seed)) + " | " + task_log + " |\n";
    }
  }
  writeTextFileAtomically(slurmDir(dir) + "/status.md", m);
  return m;
}

int runSlurmTask(const std::string& dir, uint64_t chunk, uint64_t index, int jobs, bool retry_failed) {
  const StudySettings study = readStudy(dir);
  const auto [lo, hi] = taskSeeds(study, chunk, index);
  std::vector<uint64_t> todo;
  std::size_t kept = 0;
  for (uint64_t seed = lo;; ++seed) {
    const std::optional<SeedResult> r = readSeedResult(dir, seed, NeesReading::kSkip);
    if (!r || (retry_failed && isFailure(r->status)))
      todo.push_back(seed);
    else
      ++kept;
    if (seed == hi) break;
  }
  const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
  std::fprintf(
      stderr, "gvins montecarlo task %llu (Slurm job %s): seeds %s: %zu to run, %zu finished before; %d at a time\n",
      static_cast<unsigned long long>(index), job ? job : "?", seedsText({lo, hi}).c_str(), todo.size(), kept, jobs);
  LocalEngineOptions o;
  o.jobs = jobs;
  o.threads_per_job = 1;
  o.timeout_s = study.timeout_s;
  o.total_seeds = hi - lo + 1;
  o.done_before = kept;
  const LocalEngineOutcome outcome = runLocalEngine(dir, todo, o);
  if (outcome.interrupted) {
    std::fprintf(stderr,
                 "gvins montecarlo task %llu: stopped by signal %d (Slurm time limit, scancel or preemption): the "
                 "seeds without a result run again at the next submission\n",
                 static_cast<unsigned long long>(index), outcome.signal);
    return 128 + outcome.signal;
  }
  return 0;
}

}  // namespace gvins::tools::montecarlo
