#include "carrot/cli/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <thread>

extern char** environ;

namespace carrot::cli {
namespace {

void WriteAll(int fd, const std::string& text) {
  size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its stdin: nothing more to do
    written += static_cast<size_t>(n);
  }
  close(fd);
}

}  // namespace

std::string ProcessResult::Describe() const {
  if (!started) return "could not start: " + error;
  if (signal) return "crashed: signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(exit_code);
}

std::string SelfExecutable() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("carrot") : path.string();
}

ProcessResult RunProcess(const std::vector<std::string>& argv, const ProcessIo& io) {
  ProcessResult result;
  int in_pipe[2] = {-1, -1}, err_pipe[2] = {-1, -1};
  const bool feed = !io.stdin_text.empty();
  const bool capture = static_cast<bool>(io.stderr_line);
  if ((feed && pipe2(in_pipe, O_CLOEXEC) != 0) || (capture && pipe2(err_pipe, O_CLOEXEC) != 0)) {
    result.error = std::strerror(errno);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (feed) posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  if (capture) posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  if (!io.stdout_path.empty())
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, io.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);

  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (feed) close(in_pipe[0]);
  if (capture) close(err_pipe[1]);
  if (spawned != 0) {
    if (feed) close(in_pipe[1]);
    if (capture) close(err_pipe[0]);
    result.error = argv[0] + ": " + std::strerror(spawned);
    return result;
  }
  result.started = true;

  // A child that exits before reading all of stdin must not kill us with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  std::thread feeder;
  if (feed) feeder = std::thread(WriteAll, in_pipe[1], std::cref(io.stdin_text));
  if (capture) {
    std::string pending;
    char buffer[4096];
    for (;;) {
      const ssize_t n = read(err_pipe[0], buffer, sizeof(buffer));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      pending.append(buffer, static_cast<size_t>(n));
      for (size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1))
        io.stderr_line(pending.substr(0, end));
    }
    if (!pending.empty()) io.stderr_line(pending);
    close(err_pipe[0]);
  }
  if (feeder.joinable()) feeder.join();
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

}  // namespace carrot::cli
