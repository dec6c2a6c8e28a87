#include "progress_bar.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace benderlab::cli {

ProgressBar::ProgressBar(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total), terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::advance(std::size_t done_now) {
  done_ += done_now;
  draw();
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  done_ = total_;
  last_draw_ = {};
  draw();
  if (terminal_) std::fputc('\n', stderr);
}

void ProgressBar::draw() {
  using namespace std::chrono;
  const auto now = steady_clock::now();
  const double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const double elapsed_s = duration<double>(now - start_).count();
  const double left_s = fraction > 0.0 ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
  if (terminal_) {
    // Redrawing more than ~10 times a second costs time and shows nothing new.
    if (done_ < total_ && now - last_draw_ < milliseconds(100)) return;
    last_draw_ = now;
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    fmt::print(stderr, "\r{} [{:<{}}] {}/{} ({:.0f} s elapsed, ~{:.0f} s left)  ", label_,
               std::string(static_cast<std::size_t>(filled), '#'), width, done_, total_,
               elapsed_s, left_s);
  } else {
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    fmt::print(stderr, "{}: {}/{} ({:.0f} %, {:.0f} s elapsed, ~{:.0f} s left)\n", label_, done_,
               total_, 100.0 * fraction, elapsed_s, left_s);
  }
  std::fflush(stderr);
}

void StageBars::update(const std::string& stage, double fraction) {
  if (stage != stage_) {
    finish();
    stage_ = stage;
    bar_ = std::make_unique<ProgressBar>(stage, 100);
    done_ = 0;
  }
  const auto now = static_cast<std::size_t>(std::floor(100.0 * fraction));
  if (now > done_) bar_->advance(now - done_), done_ = now;
}

void StageBars::finish() {
  if (bar_) bar_->finish();
  bar_.reset();
}

} // namespace benderlab::cli
