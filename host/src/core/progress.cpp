#include "core/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace polywear {

std::string formatDuration(double s) {
  char buf[64];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60),
                  static_cast<int>(s) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600),
                  (static_cast<int>(s) % 3600) / 60);
  }
  return buf;
}

Progress::Progress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}

void Progress::start(const std::string& task, double total) {
  std::lock_guard<std::mutex> lock(mutex_);
  task_ = task;
  total_ = total;
  done_ = 0;
  status_.clear();
  start_ = last_draw_ = std::chrono::steady_clock::now();
  drawn_ = false;
  draw(true);
}

void Progress::update(double done, const std::string& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  status_ = status;
  draw(false);
}

void Progress::draw(bool force) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (!force && since < (tty_ ? 0.25 : 10.0)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ > 0 ? std::min(1.0, done_ / total_) : 0.0;
  std::string line = task_;
  if (!status_.empty()) line += ": " + status_;
  char buf[160];
  std::snprintf(buf, sizeof buf, " [%3.0f%%] elapsed %s", 100.0 * fraction,
                formatDuration(elapsed).c_str());
  line += buf;
  if (fraction > 0.01 && fraction < 1.0)
    line += ", remaining ~" + formatDuration(elapsed * (1.0 - fraction) / fraction);
  if (tty_) {
    std::cerr << "\r\033[K" << line << std::flush;
  } else {
    std::cerr << line << "\n";
  }
  drawn_ = true;
}

void Progress::finish(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_ && drawn_) std::cerr << "\r\033[K";
  std::cerr << task_ << ": " << (message.empty() ? "done" : message) << " in "
            << formatDuration(elapsed) << "\n";
  drawn_ = false;
}

void Progress::note(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (tty_ && drawn_) std::cerr << "\r\033[K";
  std::cerr << line << "\n";
  drawn_ = false;
}

}  // namespace polywear
