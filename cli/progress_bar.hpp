#pragma once
// Progress of a long batch on stderr (never stdout, which may carry --json output).
// On a terminal: one line redrawn in place with the rate and an estimate of the time left.
// Otherwise (a log file, CI): a plain line at every 10 %, so logs stay readable.
#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

namespace benderlab::cli {

class ProgressBar {
public:
  ProgressBar(std::string label, std::size_t total);
  void advance(std::size_t done_now = 1);
  void finish();

private:
  void draw();

  std::string label_;
  std::size_t total_;
  std::size_t done_ = 0;
  int last_decile_ = -1;
  bool terminal_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

// One bar per stage, in per cent, for runs whose stages report the part done in [0, 1] (the
// compression stages, the virtual bender test); a new stage name finishes the bar before it.
class StageBars {
public:
  void update(const std::string& stage, double fraction);
  void finish();

private:
  std::string stage_;
  std::unique_ptr<ProgressBar> bar_;
  std::size_t done_ = 0;
};

} // namespace benderlab::cli
