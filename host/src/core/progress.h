/** @file Progress of long work on stderr: what, how far, elapsed and estimate. **/
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace polywear {

class Progress {
 public:
  explicit Progress(bool quiet = false);

  /** Starts a task of `total` units (e.g. revolutions of all iterations). **/
  void start(const std::string& task, double total);
  /** Sets the amount done and a short status ("iteration 3/10, revolution 2/5"). Throttled:
  redraws at most a few times per second on a terminal, every 10 s otherwise. **/
  void update(double done, const std::string& status);
  /** Ends the task line. **/
  void finish(const std::string& message = {});
  /** A line of its own (not throttled), e.g. a warning, without breaking the bar. **/
  void note(const std::string& line);
  bool quiet() const { return quiet_; }

 private:
  void draw(bool force);
  bool quiet_;
  bool tty_;
  std::mutex mutex_;
  std::string task_, status_;
  double total_ = 0.0, done_ = 0.0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

/** "1 h 02 min", "3 min 05 s", "12.3 s". **/
std::string formatDuration(double seconds);

}  // namespace polywear
