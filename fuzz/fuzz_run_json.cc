// Run JSON (eval/run_json.h, what `carrot run --json` prints): ParseRunJson on arbitrary text.
// Episodes it accepts must hold what a run can produce: counts and times >= 0, finite numbers
// (the clearance may be +inf: an obstacle-free episode).
#include <cmath>
#include <cstdint>
#include <string>

#include "carrot/eval/run_json.h"
#include "fuzz_input.h"

namespace {

bool Count(double value) { return std::isfinite(value) && value >= 0.0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using carrot::fuzz::Accepted;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto parsed = carrot::ParseRunJson(text, "fuzz.json");
  if (!parsed.ok()) {
    if (parsed.status().message().find("fuzz.json") == std::string::npos) Accepted("error without the file name");
    return 0;
  }
  for (const carrot::EpisodeResult& e : parsed.value()) {
    const carrot::EpisodeDiagnostics& d = e.diagnostics;
    if (!Count(e.trial) || !Count(e.steps) || !Count(e.time_s) || !std::isfinite(e.reward))
      Accepted("episode with a negative or non-finite trial, steps, time_s or reward");
    if (std::isnan(e.min_clearance)) Accepted("episode with a NaN clearance");
    for (int count : {e.solves, e.solves_relaxed, e.solves_infeasible, e.solves_failed, e.solves_not_converged,
                      e.fallback_steps, e.fallback_touchdowns, e.plan_calls, d.steering_changes})
      if (count < 0) Accepted("episode with a negative count");
    for (double value : {e.solve_us_mean, e.solve_us_max, e.solve_us_squares, e.plan_us_sum, e.plan_us_squares,
                         d.path_length, d.straight_line, d.turn_rate_change_sum, d.direction_change_sum})
      if (!Count(value)) Accepted("episode with a negative or non-finite time or length");
    for (double value : {d.discounted_return, d.term_sums.goal, d.term_sums.heading, d.term_sums.action,
                         d.term_sums.velocity, d.term_sums.obstacle, d.term_sums.terminal})
      if (!std::isfinite(value)) Accepted("episode with a non-finite reward term");
  }
  return 0;
}
