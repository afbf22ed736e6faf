#pragma once
// Shared by the harnesses whose loader takes a path: the input is written to a memory-backed
// file (one per process, rewritten each run, removed at exit), and a harness that finds
// accepted garbage stops with one line naming what it accepted.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "carrot/core/status.h"

namespace carrot::fuzz {

class InputFile {
 public:
  // `name` ends the file name (its extension and stem are what the loader sees).
  explicit InputFile(const std::string& name) {
    const std::filesystem::path shm("/dev/shm");
    const std::filesystem::path folder = std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
    path_ = (folder / ("carrot-fuzz-" + std::to_string(getpid()) + "-" + name)).string();
  }
  ~InputFile() {
    std::error_code error;
    std::filesystem::remove(path_, error);
  }
  const std::string& Write(const uint8_t* data, size_t size) {
    FILE* file = std::fopen(path_.c_str(), "wb");
    if (file == nullptr) std::abort();
    if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
    std::fclose(file);
    return path_;
  }
  const std::string& Write(const std::string& bytes) {
    return Write(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// CARROT_FUZZ_WRITE_SEEDS=DIR: `write(DIR)` puts the harness's valid seeds there, then the
// process exits (1, with the message, when writing failed).
template <class WriteSeeds>
void WriteSeedsIfAsked(WriteSeeds write) {
  const char* folder = std::getenv("CARROT_FUZZ_WRITE_SEEDS");
  if (folder == nullptr) return;
  const Status written = write(std::string(folder));
  if (!written.ok()) std::fprintf(stderr, "%s\n", written.message().c_str());
  std::exit(written.ok() ? 0 : 1);
}

// A loader accepted what it should have refused: a finding (libFuzzer saves the input).
[[noreturn]] inline void Accepted(const std::string& what) {
  std::fprintf(stderr, "carrot fuzz: accepted garbage: %s\n", what.c_str());
  std::abort();
}

}  // namespace carrot::fuzz
