#pragma once
// Child processes for `carrot evaluate`: each method runs in its own process so that one that
// crashes cannot take the others down.
#include <functional>
#include <string>
#include <vector>

namespace carrot::cli {

struct ProcessResult {
  bool started = false;
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  std::string error;   // why it did not start
  bool ok() const { return started && signal == 0 && exit_code == 0; }
  std::string Describe() const;  // "exit code 3", "crashed: signal 11 (Segmentation fault)"
};

struct ProcessIo {
  std::string stdin_text;                                 // written to its stdin, then closed
  std::string stdout_path;                                // its stdout goes to this file; empty: ours
  std::function<void(const std::string&)> stderr_line;    // called per stderr line; empty: ours
};

// Runs argv (argv[0] is searched on PATH when it has no '/') and waits for it.
ProcessResult RunProcess(const std::vector<std::string>& argv, const ProcessIo& io);

// The path of the running executable (to start `carrot` subcommands).
std::string SelfExecutable();

}  // namespace carrot::cli
