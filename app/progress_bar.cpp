#include "app/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace ringtwist::app {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && last_percent_ >= 0) std::fprintf(stderr, "\n");
}

void ProgressBar::update(int done, int total) {
  if (!enabled_ || total <= 0) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const int percent = 100 * done / total;
  if (percent == last_percent_) return;
  last_percent_ = percent;
  const int width = 40, filled = width * done / total;
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% (%d/%d)", label_.c_str(), filled,
               "########################################", width - filled, "", percent, done,
               total);
  std::fflush(stderr);
}

}  // namespace ringtwist::app
