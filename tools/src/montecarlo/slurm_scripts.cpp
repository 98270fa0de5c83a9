#include "gvins/tools/montecarlo/slurm_scripts.h"

#include <sstream>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"

namespace gvins::tools::montecarlo {

namespace {

/// A value that goes on an #SBATCH line or into the script as it is: sbatch splits those lines at white space
/// and honours no quoting we could rely on across versions.
bool plainWord(const std::string& v) { return v.find_first_of(" \t\r\n'\"\\") == std::string::npos; }

void checkWord(const std::string& v, const std::string& option) {
  if (!plainWord(v)) {
    throw InputError("command line", 0, option,
                     "'" + v + "': no white space, quotes or backslashes (it goes on an #SBATCH line)");
  }
}

/// 'text' for the shell.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The #SBATCH lines every job of the study gets: partition, time, memory, the extra options.
std::string commonDirectives(const SlurmOptions& o) {
  std::string d;
  if (!o.partition.empty()) d += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) d += "#SBATCH --time=" + o.time + "\n";
  if (!o.mem.empty()) d += "#SBATCH --mem=" + o.mem + "\n";
  for (const std::string& a : o.sbatch_args) d += "#SBATCH " + a + "\n";
  return d;
}

}  // namespace

void SlurmOptions::validate() const {
  if (array_chunk == 0) throw InputError("command line", 0, "--array-chunk", "must be at least 1");
  if (cpus_per_task < 1 || cpus_per_task > 1024) {
    throw InputError("command line", 0, "--cpus-per-task", "must be in 1..1024");
  }
  checkWord(partition, "--partition");
  checkWord(time, "--time");
  checkWord(mem, "--mem");
  for (const std::string& a : sbatch_args) {
    checkWord(a, "--sbatch-arg");
    if (a.size() < 2 || a[0] != '-') {
      throw InputError("command line", 0, "--sbatch-arg", "'" + a + "': expected one sbatch option (--qos=high)");
    }
    for (const char* owned : {"--array", "--output", "--error", "--dependency", "--job-name", "--chdir",
                              "--cpus-per-task", "--partition", "--time", "--mem"}) {
      const std::string o = owned;
      if (a.compare(0, o.size(), o) == 0 && (a.size() == o.size() || a[o.size()] == '=')) {
        throw InputError("command line", 0, "--sbatch-arg",
                         "'" + a + "': " + o + " is set by gvins montecarlo itself (or has its own option)");
      }
    }
  }
}

uint64_t taskCount(const StudySettings& study, uint64_t chunk) {
  const uint64_t n = study.seedCount();
  return n / chunk + (n % chunk ? 1 : 0);
}

std::pair<uint64_t, uint64_t> taskSeeds(const StudySettings& study, uint64_t chunk, uint64_t index) {
  if (chunk == 0 || index >= taskCount(study, chunk)) {
    throw InputError("command line", 0, "--task-index",
                     std::to_string(index) + " is not a task of the study (" + std::to_string(taskCount(study, chunk)) +
                         " tasks of " + std::to_string(chunk) + " seeds)");
  }
  const uint64_t lo = study.first_seed + index * chunk;
  const uint64_t hi = study.last_seed - lo < chunk - 1 ? study.last_seed : lo + (chunk - 1);
  return {lo, hi};
}

std::vector<uint64_t> tasksOfSeeds(const StudySettings& study, uint64_t chunk, const std::vector<uint64_t>& seeds) {
  std::vector<uint64_t> tasks;
  for (uint64_t s : seeds) {
    const uint64_t t = (s - study.first_seed) / chunk;
    if (tasks.empty() || tasks.back() != t) tasks.push_back(t);  // seeds come sorted: tasks do too
  }
  return tasks;
}

std::string arraySpec(const std::vector<uint64_t>& indices) {
  std::string spec;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += std::to_string(indices[i]);
    if (j > i) {
      spec += '-';  // not "-" + to_string(...): g++ 12 warns falsely (-Wrestrict) on that concatenation
      spec += std::to_string(indices[j]);
    }
    i = j + 1;
  }
  return spec;
}

std::vector<uint64_t> parseArraySpec(std::string spec) {
  if (!spec.empty() && spec.front() == '[') spec = spec.substr(1, spec.find(']') - 1);
  spec = spec.substr(0, spec.find('%'));
  std::vector<uint64_t> v;
  std::stringstream ss(spec);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const size_t dash = part.find('-');
    const std::optional<uint64_t> a = sim::parseSeed(part.substr(0, dash));
    const std::optional<uint64_t> b = dash == std::string::npos ? a : sim::parseSeed(part.substr(dash + 1));
    if (!a || !b || *b < *a || *b - *a > 1000000) return {};
    for (uint64_t i = *a;; ++i) {
      v.push_back(i);
      if (i == *b) break;
    }
  }
  return v;
}

std::string slurmDir(const std::string& dir) { return dir + "/slurm"; }
std::string arrayScriptPath(const std::string& dir, int submission) {
  return slurmDir(dir) + "/array_" + std::to_string(submission) + ".sbatch";
}
std::string aggregateScriptPath(const std::string& dir, int submission) {
  return slurmDir(dir) + "/aggregate_" + std::to_string(submission) + ".sbatch";
}
std::string taskLogPath(const std::string& dir, const std::string& array_job, uint64_t index) {
  return slurmDir(dir) + "/logs/task_" + array_job + "_" + std::to_string(index) + ".log";
}

std::string arrayScript(const std::string& dir, int submission, const StudySettings& study,
                        const std::vector<uint64_t>& indices, const SlurmOptions& o) {
  const std::string chunk = std::to_string(o.array_chunk);
  std::string s = "#!/bin/bash\n";
  s += "# gvins montecarlo --engine slurm, submission " + std::to_string(submission) + " of the study in " + dir + "\n";
  s += "# (doc/slurm.md). Array task I runs the seeds " + std::to_string(study.first_seed) + " + I x " + chunk +
       " onwards (" + chunk + " per task, at most " + std::to_string(study.last_seed) +
       ") that have no result yet,\n"
       "# each as `gvins montecarlo --worker DIR --seed S` in a process of its own (log: DIR/seeds/seed_S.log).\n";
  s += "#SBATCH --job-name=gvins-mc\n";
  s += "#SBATCH --array=" + arraySpec(indices) + "\n";
  s += "#SBATCH --output=" + slurmDir(dir) + "/logs/task_%A_%a.log\n";
  s += "#SBATCH --chdir=" + dir + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  s += commonDirectives(o);
  if (!o.render_cache.empty()) s += "export GVINS_RENDER_CACHE=" + shellQuote(o.render_cache) + "\n";
  s += "exec " + shellQuote(o.program) + " montecarlo --task " + shellQuote(dir) + " --array-chunk " + chunk +
       " --task-index \"${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit this file with sbatch}\" --jobs " +
       std::to_string(o.cpus_per_task) + (o.retry_failed ? " --retry-failed" : "") + "\n";
  return s;
}

std::string aggregateScript(const std::string& dir, int submission, const std::string& array_job,
                            const SlurmOptions& o) {
  std::string s = "#!/bin/bash\n";
  s += "# gvins montecarlo --engine slurm, submission " + std::to_string(submission) +
       ": the aggregation, after any end of the array job " + array_job +
       "\n# (afterany: failed seeds are reported, not hidden). The same as `gvins montecarlo --aggregate DIR` by "
       "hand.\n";
  s += "#SBATCH --job-name=gvins-mc-aggregate\n";
  s += "#SBATCH --dependency=afterany:" + array_job + "\n";
  s += "#SBATCH --output=" + slurmDir(dir) + "/logs/aggregate_%j.log\n";
  s += "#SBATCH --chdir=" + dir + "\n";
  s += "#SBATCH --cpus-per-task=1\n";
  s += commonDirectives(o);
  s += "exec " + shellQuote(o.program) + " montecarlo --aggregate " + shellQuote(dir);
  if (!o.slurm_bin.empty()) s += " --slurm-bin " + shellQuote(o.slurm_bin);
  s += o.plots ? "\n" : " --no-plots\n";
  return s;
}

}  // namespace gvins::tools::montecarlo
