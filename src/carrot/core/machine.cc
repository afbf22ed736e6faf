#include "carrot/core/machine.h"

#include <ctime>
#include <fstream>
#include <thread>

namespace carrot {

std::string MachineDescription() {
  const std::string threads = std::to_string(std::thread::hardware_concurrency()) + " threads";
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2) + ", " + threads;
  }
  return "unknown CPU, " + threads;
}

std::string UtcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

}  // namespace carrot
