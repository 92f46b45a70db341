// libFuzzer target over the whole front end: any bytes in, a LoadResult out, never a
// crash, a hang or a sanitizer report. Every diagnostic is also formatted.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dsl/frontend.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  // Smaller limits than a real run: the sanitizers make each step ~10x dearer, and the
  // limits' own paths are what matters here.
  crazysim::dsl::Limits limits;
  limits.max_drones = 64;
  limits.max_loop_iterations = 500;
  limits.max_eval_steps = 50000;
  limits.max_variants = 20;
  crazysim::dsl::LoadResult result = crazysim::dsl::load_scenario_text(text, "fuzz.scn", limits);
  std::size_t total = 0;
  for (const auto& d : result.diagnostics) total += crazysim::dsl::format_diagnostic(d).size();
  // A file with errors yields no scenario; one without yields at least one.
  if (result.ok() == result.variants.empty()) __builtin_trap();
  (void)total;
  return 0;
}
