#pragma once
// What a measurement ran on and when, for reports.
#include <string>

namespace carrot {

// CPU model and hardware thread count, e.g. "AMD EPYC 7B13, 2 threads".
std::string MachineDescription();
// The current UTC time as "YYYY-MM-DD HH:MM UTC".
std::string UtcTimestamp();

}  // namespace carrot
