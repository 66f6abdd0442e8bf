#pragma once
// Progress of a long run on stderr: percent, simulated time, estimated time left. On a terminal
// one line is rewritten in place; otherwise a plain line about every 10 %. Silent with --quiet.
#include <chrono>
#include <string>

namespace hygear {

class Progress {
 public:
  /// end_time <= 0: a count of `unit` (e.g. sweep points) without simulated time.
  Progress(std::string label, long total_steps, double end_time, std::string unit = "steps");
  void update(long step, double time);
  void finish(long step, double time);

 private:
  std::string label_;
  long total_;
  double end_time_;
  std::string unit_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace hygear
