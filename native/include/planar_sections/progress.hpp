// SPDX-License-Identifier: GPL-3.0-or-later
// Progress of a long core call, and a request to stop it. One thread runs the call and reports
// (stage name, fraction); another reads the report and may cancel. The call polls the flag at
// safe points and stops there with Error(ErrorCode::Cancelled), leaving nothing half-made.
#pragma once

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>

#include "planar_sections/errors.hpp"

namespace planar_sections {

class Progress {
 public:
  /// Ask the running call to stop at its next safe point (any thread).
  void cancel() noexcept { cancelled_.store(true); }
  bool cancelled() const noexcept { return cancelled_.load(); }
  /// Throws Error(ErrorCode::Cancelled) once cancel() was called.
  void check() const {
    if (cancelled()) throw Error(ErrorCode::Cancelled, "cancelled");
  }

  /// Enter a stage that spans [start, end] of the whole call (fractions 0–1); checks first.
  void begin_stage(const std::string& name, double start, double end) {
    check();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stage_ = name;
    }
    start_ = start;
    end_ = std::max(start, end);
    fraction_.store(std::max(fraction_.load(), start));
  }
  /// The current stage is `f` (0–1) done; checks the flag (the call's safe points).
  void update(double f) {
    set_fraction(f);
    check();
  }
  /// Like update() without the check: for worker threads, which must not throw (they test
  /// cancelled() and stop; the thread that joins them calls check()).
  void set_fraction(double f) noexcept {
    const double start = start_.load(), end = end_.load();
    const double overall = start + std::clamp(f, 0.0, 1.0) * (end - start);
    double seen = fraction_.load();
    while (overall > seen && !fraction_.compare_exchange_weak(seen, overall)) {
    }
  }
  void finish() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stage_ = "done";
    }
    fraction_.store(1.0);
  }

  std::string stage() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stage_;
  }
  /// Of the whole call, 0–1, never decreasing.
  double fraction() const noexcept { return fraction_.load(); }

 private:
  std::atomic<bool> cancelled_{false};
  std::atomic<double> fraction_{0.0};
  std::atomic<double> start_{0.0}, end_{1.0};
  mutable std::mutex mutex_;
  std::string stage_ = "starting";
};

/// Null-safe helpers for the optional Progress* parameters of long calls.
inline void progress_update(Progress* p, double f) {
  if (p) p->update(f);
}
inline void progress_check(const Progress* p) {
  if (p) p->check();
}

}  // namespace planar_sections
