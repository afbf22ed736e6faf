#include "carrot/core/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace carrot {

std::filesystem::path TemporarySibling(const std::filesystem::path& path) {
  return path.parent_path() /
         ("." + path.filename().string() + ".tmp." + std::to_string(static_cast<long>(::getpid())));
}

Status CommitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    return Status::Error(path.string() + ": cannot rename temporary file into place");
  }
  return Status::Ok();
}

Status WriteFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  if (error) return Status::Error(path.parent_path().string() + ": cannot create folder: " + error.message());
  const std::filesystem::path temporary = TemporarySibling(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Status::Error(path.string() + ": cannot open for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, error);
      return Status::Error(path.string() + ": write failed");
    }
  }
  return CommitTemporary(temporary, path);
}

}  // namespace carrot
