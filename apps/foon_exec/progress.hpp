// foon_exec's progress output while trials run, on stderr (stdout carries
// the results only).
//
// Three styles (progress_style()):
// * Live (stderr is a terminal, no --verbose): one status line rewritten in
//   place ("\r", text, "\x1b[K" = clear to the end of the line), cut to the
//   terminal's width, e.g.
//     trial 1/3 seed 11 | step 4/9 pour_vodka_0 | 12.3 s, sim 45.6 s | (pick-from-cell cup
//     cell_0_1)
//   erased before any other line is printed (clear()) and when the display
//   goes away.
// * Lines (stderr is not a terminal, or --verbose, whose traces scroll on
//   stderr): plain lines, no "\r": one when a trial starts, per macro plan,
//   per macro step start and end, per repair. They start with "trial k/N",
//   never with "seed " (the per-trial result lines do).
// * Quiet (--quiet): nothing.
// With --jobs J > 1 the workers print nothing; the parent shows which trials
// are done and which are running ("trials done d/N, running: seed 13, seed 14",
// live on a terminal, one line per finished trial otherwise), updated as
// workers start and end.
//
// Times: wall-clock seconds since the trial (or the run) started; simulated
// seconds since the robot started (Bullet only, from set_sim_time()).
//
// Header-only for the same reason as report.hpp. POSIX (isatty, ioctl).
#pragma once

#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "foon/planning/hierarchical_planner.hpp"

namespace foon_exec {

enum class ProgressStyle { Live, Lines, Quiet };

/// Quiet with --quiet; Live when stderr (where progress goes) is a terminal and
/// --verbose is off; else Lines.
inline ProgressStyle progress_style(bool quiet, bool verbose) {
  if (quiet) return ProgressStyle::Quiet;
  return ::isatty(STDERR_FILENO) == 1 && !verbose ? ProgressStyle::Live : ProgressStyle::Lines;
}

/// "12.3" (digits after the point)
inline std::string seconds_text(double s, int digits = 1) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << s;
  return out.str();
}

/// Writes the status line (Live) or progress lines (Lines) to one stream.
class ProgressDisplay {
 public:
  ProgressDisplay(std::ostream& out, ProgressStyle style) : out_(out), style_(style) {}
  ~ProgressDisplay() { clear(); }
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  ProgressStyle style() const { return style_; }

  /// Live: replaces the status line with `text` (cut to the terminal width).
  void status(const std::string& text) {
    if (style_ != ProgressStyle::Live) return;
    const std::size_t width = terminal_width();
    std::string shown = text;
    if (shown.size() >= width) shown = shown.substr(0, width > 4 ? width - 4 : 0) + "...";
    out_ << '\r' << shown << "\x1b[K" << std::flush;
    showing_ = true;
  }
  /// Lines: prints `text` as a line of its own (flushed).
  void line(const std::string& text) {
    if (style_ != ProgressStyle::Lines) return;
    out_ << text << std::endl;
  }
  /// Live: erases the status line, so that a regular line can be printed.
  void clear() {
    if (!showing_) return;
    out_ << "\r\x1b[K" << std::flush;
    showing_ = false;
  }

 private:
  static std::size_t terminal_width() {
    winsize size{};
    if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    return 80;
  }

  std::ostream& out_;
  ProgressStyle style_;
  bool showing_ = false;
};

/// The progress of one trial, told by the HierarchicalPlanner (and by the
/// Bullet executor's samples through set_sim_time()).
class TrialProgress : public foon::HierarchicalObserver {
 public:
  /// `position`: 1-based place of the trial among the `count` run.
  TrialProgress(ProgressDisplay& display, std::size_t position, std::size_t count,
                std::uint64_t seed)
      : display_(display),
        prefix_("trial " + std::to_string(position) + "/" + std::to_string(count)),
        seed_(seed),
        start_(std::chrono::steady_clock::now()) {
    display_.line(prefix_ + " (seed " + std::to_string(seed_) + "): started");
    show();
  }

  /// Simulated seconds since the robot started; refreshes the status line at most 10 times a
  /// second.
  void set_sim_time(double sim_s) {
    sim_s_ = sim_s;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_shown_ < std::chrono::milliseconds(100)) return;
    show();
  }

  void on_macro_plan(const std::vector<foon::pddl::PlanStep>& plan, double planning_s,
                     std::size_t first_step) override {
    macro_length_ = first_step + plan.size();
    display_.line(prefix_ + " (seed " + std::to_string(seed_) + "): " +
                  (first_step == 0
                       ? "macro plan of "
                       : "macro plan again from step " + std::to_string(first_step + 1) + ": ") +
                  std::to_string(plan.size()) + " steps in " + seconds_text(planning_s, 2) + " s");
    show();
  }
  void on_step_start(std::size_t step, const foon::pddl::PlanStep& macro_step,
                     const foon::PredicateSet&) override {
    step_ = step;
    macro_action_ = macro_step.action;
    micro_action_.clear();
    step_start_wall_s_ = wall_s();
    step_start_sim_s_ = sim_s_;
    display_.line(step_text() + " started");
    show();
  }
  void on_micro_plan(std::size_t, const std::vector<foon::pddl::PlanStep>& plan,
                     double planning_s) override {
    micro_action_ = "micro plan of " + std::to_string(plan.size()) + " in " +
                    seconds_text(planning_s, 2) + " s";
    show();
  }
  void on_micro_action(std::size_t, const foon::pddl::PlanStep& action) override {
    micro_action_ = action.text();
    show();
  }
  void on_repair(const foon::RepairRecord& repair) override {
    display_.line(step_text() + ": " +
                  (repair.level == foon::RepairRecord::Level::Micro ? "micro" : "macro") +
                  " repair " + (repair.replanned ? "re-planned" : "found no plan") + ": " +
                  repair.cause.text());
  }
  void on_step_end(std::size_t, const foon::PredicateSet&, bool success) override {
    std::string text = step_text() + (success ? " done" : " failed") + " after " +
                       seconds_text(wall_s() - step_start_wall_s_) + " s";
    if (sim_s_)
      text += ", " + seconds_text(*sim_s_ - step_start_sim_s_.value_or(0.0)) + " s simulated";
    display_.line(text);
    show();
  }

 private:
  double wall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  /// "trial 1/3 (seed 11): step 4/9 (pour_vodka_0)"
  std::string step_text() const {
    return prefix_ + " (seed " + std::to_string(seed_) + "): step " + std::to_string(step_ + 1) +
           "/" + std::to_string(macro_length_) + " (" + macro_action_ + ")";
  }
  void show() {
    last_shown_ = std::chrono::steady_clock::now();
    if (display_.style() != ProgressStyle::Live) return;
    std::string text = prefix_ + " seed " + std::to_string(seed_);
    if (!macro_action_.empty())
      text += " | step " + std::to_string(step_ + 1) + "/" + std::to_string(macro_length_) + " " +
              macro_action_;
    else
      text += " | macro planning";
    text += " | " + seconds_text(wall_s()) + " s";
    if (sim_s_) text += ", sim " + seconds_text(*sim_s_) + " s";
    if (!micro_action_.empty()) text += " | " + micro_action_;  // last: what a narrow terminal cuts
    display_.status(text);
  }

  ProgressDisplay& display_;
  std::string prefix_;
  std::uint64_t seed_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_shown_{};
  std::size_t macro_length_ = 0;
  std::size_t step_ = 0;
  std::string macro_action_;
  std::string micro_action_;
  double step_start_wall_s_ = 0.0;
  std::optional<double> sim_s_;
  std::optional<double> step_start_sim_s_;
};

/// The parent's view of a --jobs run: which trials are done, which are running.
class JobsProgress {
 public:
  /// seeds[j]: the seed of job j.
  JobsProgress(ProgressDisplay& display, std::vector<std::uint64_t> seeds)
      : display_(display),
        seeds_(std::move(seeds)),
        running_(seeds_.size(), false),
        start_(std::chrono::steady_clock::now()) {}

  void started(std::size_t job) {
    running_[job] = true;
    show(std::nullopt);
  }
  void finished(std::size_t job) {
    running_[job] = false;
    ++done_;
    show(job);
  }

 private:
  void show(std::optional<std::size_t> just_finished) {
    std::string text = "trials done " + std::to_string(done_) + "/" + std::to_string(seeds_.size());
    if (just_finished) text += ": seed " + std::to_string(seeds_[*just_finished]) + " finished";
    std::string running;
    for (std::size_t j = 0; j < seeds_.size(); ++j)
      if (running_[j])
        running += (running.empty() ? "" : ", ") + std::string("seed ") + std::to_string(seeds_[j]);
    if (!running.empty()) text += (just_finished ? "; running: " : ", running: ") + running;
    text += " | " +
            seconds_text(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()) +
            " s";
    if (just_finished) display_.line(text);
    display_.status(text);
  }

  ProgressDisplay& display_;
  std::vector<std::uint64_t> seeds_;
  std::vector<bool> running_;
  std::size_t done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace foon_exec
