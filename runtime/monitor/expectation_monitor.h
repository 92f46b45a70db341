// The monitor of one expectation: it records, tick by tick, the values of the formula's
// atoms (per drone of each quantified set), and at the end evaluates the formula by its
// written semantics (docs/verification.md, "What a verdict means") with linear-time
// sliding-window minima and maxima. Checked against the tests' direct reference
// evaluator by tests/runtime/monitor/stl_differential_test.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "runtime/monitor/expectation_result.h"
#include "runtime/monitor/observation.h"

namespace crazysim::rt {

class FormulaProgram;  // runtime/monitor/formula_program.h

class ExpectationMonitor {
 public:
  // `observed`: the firmware variables the run samples into DroneObservation::values.
  ExpectationMonitor(const dsl::Expectation& expectation, dsl::SimTime run_end,
                     const std::vector<std::string>& drone_names,
                     const ObservedVariables& observed = {});
  ~ExpectationMonitor();
  ExpectationMonitor(ExpectationMonitor&&) noexcept;
  ExpectationMonitor& operator=(ExpectationMonitor&&) noexcept;

  // Empty when the expectation can be judged; else why not (the run reports it as an error).
  const std::string& problem() const;

  // Observes the fleet at tick t (called at t = 0, 1 ms, 2 ms, ... in order).
  void observe(dsl::SimTime t, const std::vector<DroneObservation>& drones);

  // The verdict, margin and worst point over the ticks observed so far.
  ExpectationResult result() const;

 private:
  std::unique_ptr<FormulaProgram> program_;
  const dsl::Expectation* exp_;
  std::vector<std::string> names_;
};

// Every firmware variable the expectations read (log(d, ...) and param(d, ...)), each once,
// in the order first read.
ObservedVariables observed_variables(const std::vector<dsl::Expectation>& expectations);

// Whether any expectation reads a signal of this kind (a run computes the costly ones, such
// as `clearance`, only then).
bool reads_signal(const std::vector<dsl::Expectation>& expectations, dsl::SignalKind kind);

}  // namespace crazysim::rt
