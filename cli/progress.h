// A one-line progress bar on stderr, shown only on a terminal and only once a run has
// taken longer than a couple of seconds, so logs and pipes stay clean.
#pragma once
#include <unistd.h>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace brdfgen::cli {

class Progress {
 public:
  explicit Progress(std::string label)
      : label_(std::move(label)), start_(std::chrono::steady_clock::now()), tty_(::isatty(2)) {}
  void update(uint64_t done, uint64_t total) {
    if (!tty_) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (s < 2.0) return;
    const int width = 30, filled = total ? static_cast<int>(width * done / total) : width;
    std::fprintf(stderr, "\r%s [%s%s] %3d%% %.0fs", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), total ? static_cast<int>(100 * done / total) : 100, s);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }
  ~Progress() { finish(); }

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  bool shown_ = false;
};

}  // namespace brdfgen::cli
