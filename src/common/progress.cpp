#include "common/progress.hpp"

#include <cstdio>

#include <fmt/format.h>
#include <unistd.h>

namespace pedroute {

Progress::Progress(std::string label, long total)
    : label_(std::move(label)), total_(total), tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(long done, const std::string& detail) {
  if (!tty_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double pct = total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 0.0;
  std::string line = fmt::format("\r{}: {}/{} ({:.0f}%) {:.1f}s {}", label_, done, total_, pct, elapsed, detail);
  std::fputs(line.c_str(), stderr);
  std::fputs("\x1b[K", stderr);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!tty_ || finished_) return;
  finished_ = true;
  std::fputs("\n", stderr);
}

}  // namespace pedroute
