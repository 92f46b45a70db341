// Statistical expectations (`expect ... in 95 % of seeds`) judged over a seed sweep.
// A sweep over the seed turns one file into runs, one per seed; other sweeps multiply
// them. The runs of a file that differ only in their seed form a group (named by the
// variant without its `seed=N` part: "" when only the seed is swept, "latency=20ms" when
// the latency is swept too). In each group a statistical expectation holds when at least
// P % of its seeds satisfy it (pass, or xfail for `... fails`); a seed whose run had errors
// does not satisfy it. A pure function of the runs, in report order: the same runs give
// the same statistics whatever order they came in (shards, -j), so `crazysim merge`
// recomputes them from the merged runs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

// One seed's outcome of a statistical expectation.
struct SeedOutcome {
  std::uint64_t seed = 0;
  std::string variant;              // the run's full variant ("seed=3", "latency=20ms,seed=3")
  Verdict verdict = Verdict::Pass;  // pass/xfail: satisfied; fail; error: the run had errors
  std::optional<double> margin;
};

struct SeedStatistic {
  std::string file;
  std::string group;  // the variant without the seed ("" when only the seed is swept)
  std::string name;   // the expectation's name (JUnit id with the file and group)
  int line = 0;
  std::string text;  // the predicate as written
  std::string unit;
  double share = 1;        // required share of the seeds, 0..1
  bool must_fail = false;  // `... fails in P % of seeds`: satisfied by the seeds where it fails
  int seeds = 0;           // seeds in the group
  int satisfied = 0;
  int required = 0;                    // seeds that must satisfy it: ceil(share * seeds)
  Verdict verdict = Verdict::Pass;     // pass (xfail for `fails`) when satisfied >= required
  std::optional<double> worst_margin;  // smallest margin over the seeds
  std::optional<std::uint64_t> worst_seed;
  std::optional<double> median_margin;  // the typical seed
  std::vector<SeedOutcome> outcomes;    // in report order
};

// "latency=20ms,seed=3" -> "latency=20ms"; "seed=3" -> ""; a variant without a seed is kept.
std::string seed_group(const std::string& variant);

// Every statistical expectation of `runs`, by group in report order, then in the order of
// the expectations in the file.
std::vector<SeedStatistic> seed_statistics(const std::vector<RunResult>& runs);

// "in 95 % of seeds"
std::string share_text(double share);

// "margin -0.012 m" or "no margin"
std::string margin_phrase(const std::optional<double>& margin, const std::string& unit,
                          int decimals = 4);

// "11 of 20 seeds satisfy it (19 needed, in 95 % of seeds); worst margin -0.012 m (seed 7),
// median margin 0.003 m"
std::string statistic_summary(const SeedStatistic& s);

}  // namespace crazysim::rt::report
