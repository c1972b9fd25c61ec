// check_pair_reachability(): the h^2 fixpoint over a ground task's atoms.
#include "foon/pddl/pair_reachability.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "foon/error.hpp"

namespace foon::pddl {
namespace {

using Clock = std::chrono::steady_clock;

/// Largest PairReachabilityOptions::max_atoms accepted.
constexpr std::size_t kMaxAtomsBound = 65'536;
/// Largest PairReachabilityOptions::max_action_atoms accepted.
constexpr std::uint64_t kMaxActionAtomsBound = std::uint64_t{1} << 32;

/// A table of bits, one row of `columns` bits per row index.
class BitTable {
 public:
  BitTable(std::size_t rows, std::size_t columns)
      : words_((columns + 63) / 64), bits_(rows * words_, 0) {}
  std::size_t words() const { return words_; }
  bool get(std::size_t row, std::size_t column) const {
    return (bits_[row * words_ + column / 64] >> (column % 64)) & 1u;
  }
  /// Sets the bit; true when it was not set.
  bool set(std::size_t row, std::size_t column) {
    std::uint64_t& word = bits_[row * words_ + column / 64];
    const std::uint64_t mask = std::uint64_t{1} << (column % 64);
    if (word & mask) return false;
    word |= mask;
    return true;
  }
  const std::uint64_t* row(std::size_t r) const { return bits_.data() + r * words_; }

 private:
  std::size_t words_;
  std::vector<std::uint64_t> bits_;
};

/// The pairs of atoms reachable together, symmetric; the pair {p, p} is p
/// alone, so row p holds exactly the atoms reachable together with p.
class Pairs {
 public:
  explicit Pairs(std::size_t atoms) : table_(atoms, atoms) {}
  std::size_t words() const { return table_.words(); }
  bool get(AtomId p, AtomId q) const { return table_.get(p, q); }
  bool set(AtomId p, AtomId q) {
    const bool fresh = table_.set(p, q);
    table_.set(q, p);
    return fresh;
  }
  const std::uint64_t* row(AtomId p) const { return table_.row(p); }

 private:
  BitTable table_;
};

}  // namespace

const char* to_string(PairReachability::Verdict verdict) {
  switch (verdict) {
    case PairReachability::Verdict::Unsolvable:
      return "unsolvable";
    case PairReachability::Verdict::NoProof:
      return "no-proof";
    case PairReachability::Verdict::Skipped:
      return "skipped";
  }
  return "no-proof";
}

void validate(const PairReachabilityOptions& options) {
  if (options.max_atoms > kMaxAtomsBound)
    throw Error("PairReachabilityOptions::max_atoms must be at most " +
                std::to_string(kMaxAtomsBound) + ", got " + std::to_string(options.max_atoms));
  if (options.max_action_atoms > kMaxActionAtomsBound)
    throw Error("PairReachabilityOptions::max_action_atoms must be at most 2^32, got " +
                std::to_string(options.max_action_atoms));
  if (!(options.max_time_s >= 0))
    throw Error("PairReachabilityOptions::max_time_s must be 0 (none) or positive");
}

PairReachability check_pair_reachability(const GroundTask& task,
                                         const PairReachabilityOptions& options) {
  validate(options);
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  PairReachability out;
  const auto finish = [&](PairReachability r) {
    r.time_s = elapsed();
    return r;
  };
  if (!task.solvable) return finish(out);
  const std::size_t n = task.atoms.size();
  const std::size_t m = task.actions.size();
  if (n > options.max_atoms || (n > 0 && m > options.max_action_atoms / n)) {
    out.verdict = PairReachability::Verdict::Skipped;
    out.reason = "the task (" + std::to_string(n) + " atoms, " + std::to_string(m) +
                 " actions) is past the size limits of the check";
    return finish(out);
  }

  Pairs pairs(n);
  const std::size_t words = pairs.words();
  for (AtomId p : task.init)
    for (AtomId q : task.init) pairs.set(p, q);

  // Per action: applicable (its preconditions pairwise reachable), and the
  // atoms r it need not look at again: its own adds and deletes (never
  // carried along it) and those already carried (each of its adds made
  // reachable with r).
  std::vector<char> applicable(m, 0);
  BitTable done(m, n);
  for (std::size_t k = 0; k < m; ++k) {
    for (AtomId p : task.actions[k].add) done.set(k, p);
    for (AtomId p : task.actions[k].del) done.set(k, p);
  }
  const auto preconditions_hold = [&](const GroundAction& a) {
    for (std::size_t i = 0; i < a.pre.size(); ++i)
      for (std::size_t j = i; j < a.pre.size(); ++j)
        if (!pairs.get(a.pre[i], a.pre[j])) return false;
    return true;
  };
  std::vector<std::uint64_t> reached(words, 0);  // atoms reachable alone
  for (AtomId p : task.init) reached[p / 64] |= std::uint64_t{1} << (p % 64);
  std::vector<std::uint64_t> candidates(words);
  bool changed = true;
  while (changed) {
    changed = false;
    ++out.layers;
    for (std::size_t k = 0; k < m; ++k) {
      const GroundAction& a = task.actions[k];
      if (!applicable[k]) {
        if (!preconditions_hold(a)) continue;
        applicable[k] = 1;
        for (AtomId p : a.add) {
          reached[p / 64] |= std::uint64_t{1} << (p % 64);
          for (AtomId q : a.add) changed |= pairs.set(p, q);
        }
      }
      // r is carried along a when r is reachable with every precondition:
      // the rows of the preconditions in the pair table, ANDed.
      const std::uint64_t* skip = done.row(k);
      const std::uint64_t* first = a.pre.empty() ? reached.data() : pairs.row(a.pre.front());
      for (std::size_t w = 0; w < words; ++w) candidates[w] = first[w] & ~skip[w];
      for (std::size_t i = 1; i < a.pre.size(); ++i) {
        const std::uint64_t* row = pairs.row(a.pre[i]);
        for (std::size_t w = 0; w < words; ++w) candidates[w] &= row[w];
      }
      for (std::size_t w = 0; w < words; ++w) {
        for (std::uint64_t bits = candidates[w]; bits != 0; bits &= bits - 1) {
          const AtomId r =
              static_cast<AtomId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
          done.set(k, r);
          for (AtomId p : a.add) changed |= pairs.set(p, r);
        }
      }
      if (options.max_time_s > 0 && (k % 64) == 0 && elapsed() > options.max_time_s) {
        out.verdict = PairReachability::Verdict::Skipped;
        out.reason = "the check did not finish within its time limit";
        return finish(out);
      }
    }
  }

  const auto is_reached = [&](AtomId p) { return pairs.get(p, p); };

  for (std::size_t i = 0; i < task.goal.size(); ++i) {
    const AtomId g = task.goal[i];
    if (!is_reached(g)) {
      out.verdict = PairReachability::Verdict::Unsolvable;
      out.reason = "the goal atom " + task.atom_text(g) +
                   " is not reachable (pairs of atoms reachable together, h^2)";
      return finish(out);
    }
    for (std::size_t j = i + 1; j < task.goal.size(); ++j) {
      const AtomId h = task.goal[j];
      if (is_reached(h) && !pairs.get(g, h)) {
        out.verdict = PairReachability::Verdict::Unsolvable;
        out.reason = "the goal atoms " + task.atom_text(g) + " and " + task.atom_text(h) +
                     " never hold together (pairs of atoms reachable together, h^2)";
        return finish(out);
      }
    }
  }
  return finish(out);
}

}  // namespace foon::pddl
