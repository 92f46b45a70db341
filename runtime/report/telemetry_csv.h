// Telemetry of a run as CSV, one row per drone and sample ("long" form, ready for
// pandas, R or a spreadsheet's pivot): time_s, drone, true position, reference, error.
#pragma once

#include <string>

#include "runtime/sim/run_result.h"

namespace crazysim::rt::report {

// The CSV text (header line first); empty cells where a value is NaN.
std::string traces_csv(const RunResult& run);

// The radio's counters of a run, one row per drone and direction (uplink first):
// drone, radio, direction, sent, delivered, retried, lost, and the delivered packets'
// latency quantiles p50, p99 and the maximum, as the lower edge of their 1 ms bucket.
std::string radio_csv(const RunResult& run);

// A number for a CSV cell: fixed decimals, "" for NaN/inf.
std::string csv_number(double v, int decimals = 6);

// A CSV cell, quoted when it holds a comma, quote or newline.
std::string csv_text(const std::string& s);

}  // namespace crazysim::rt::report
