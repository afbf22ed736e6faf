#pragma once
// The JSON object `carrot run --json` prints (SPEC 12) and its reader, used by `carrot evaluate`
// to collect the runs it starts as separate processes.
#include <string>
#include <vector>

#include "carrot/core/status.h"
#include "carrot/eval/metrics.h"

namespace carrot {

// `pretty` indents by two spaces; otherwise compact.
std::string RunJson(const Summary& summary, const std::vector<EpisodeResult>& episodes, bool pretty = true);

// Reads the episodes of a run JSON back (what Summarise and TimeRatio need); `source` names the
// text in error messages.
StatusOr<std::vector<EpisodeResult>> ParseRunJson(const std::string& text, const std::string& source);

}  // namespace carrot
