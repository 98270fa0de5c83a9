#include "gvins/tools/montecarlo/progress.h"

#include <cstdio>

namespace gvins::tools::montecarlo {

StudyProgress::StudyProgress(std::size_t total, std::size_t done_before, bool terminal)
    : total_(total), done_before_(done_before), terminal_(terminal), start_(std::chrono::steady_clock::now()) {}

std::string StudyProgress::etaText() const {
  if (done_ == 0) return "ETA --";
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double remaining = static_cast<double>(total_ - done_before_ - done_) * elapsed / static_cast<double>(done_);
  const long s = static_cast<long>(remaining + 0.5);
  char buf[48];
  std::snprintf(buf, sizeof buf, "ETA %ld:%02ld", s / 60, s % 60);
  return buf;
}

void StudyProgress::finished(uint64_t seed, const std::string& status, bool failed, bool diverged, double wall_s) {
  ++done_;
  failed_ += failed ? 1 : 0;
  diverged_ += diverged ? 1 : 0;
  if (terminal_) {
    // Failures get a line of their own above the bar, so they stay visible.
    if (failed || diverged) {
      std::fprintf(stderr, "\r\033[Kseed %llu: %s (%.1f s), see seeds/seed_%llu.log\n",
                   static_cast<unsigned long long>(seed), status.c_str(), wall_s,
                   static_cast<unsigned long long>(seed));
    }
    if (running_ > 0) --running_;  // the seed that finished was counted at the last tick
    draw(running_);
    return;
  }
  std::fprintf(stderr, "seed %llu: %s (%.1f s) [%zu/%zu done, %zu failed, %zu diverged, %s]\n",
               static_cast<unsigned long long>(seed), status.c_str(), wall_s, done_before_ + done_, total_, failed_,
               diverged_, etaText().c_str());
}

void StudyProgress::tick(std::size_t running) {
  running_ = running;
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(250)) return;
  draw(running);
}

void StudyProgress::draw(std::size_t running) {
  const std::size_t done = done_before_ + done_;
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar += std::string(static_cast<size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r\033[K[%s] %zu/%zu seeds, %zu failed, %zu diverged, %zu running, %s", bar.c_str(), done,
               total_, failed_, diverged_, running, etaText().c_str());
  std::fflush(stderr);
  drawn_ = true;
  last_draw_ = std::chrono::steady_clock::now();
}

void StudyProgress::close() {
  if (terminal_ && drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace gvins::tools::montecarlo
