#pragma once
// How a walking episode ends (SPEC 7).
#include <optional>
#include <string>

namespace carrot {

enum class Outcome { kRunning, kSuccess, kCollision, kFall, kTimeout };

inline const char* OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kRunning: return "running";
    case Outcome::kSuccess: return "success";
    case Outcome::kCollision: return "collision";
    case Outcome::kFall: return "fall";
    case Outcome::kTimeout: return "timeout";
  }
  return "unknown";
}

inline std::optional<Outcome> OutcomeFromName(const std::string& name) {
  for (Outcome o : {Outcome::kRunning, Outcome::kSuccess, Outcome::kCollision, Outcome::kFall, Outcome::kTimeout})
    if (name == OutcomeName(o)) return o;
  return std::nullopt;
}

}  // namespace carrot
