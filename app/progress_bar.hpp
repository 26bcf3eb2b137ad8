#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal. Thread-safe.
#include <mutex>
#include <string>

namespace ringtwist::app {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(int done, int total);

 private:
  std::string label_;
  bool enabled_ = false;
  int last_percent_ = -1;
  std::mutex mutex_;
};

}  // namespace ringtwist::app
