#include "carrot/core/data_path.h"

#include <vector>

#include "carrot/core/version.h"

namespace carrot {

std::filesystem::path FindDataPath(const std::filesystem::path& relative) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (relative.is_absolute() || fs::exists(relative, error)) return relative;
  std::vector<fs::path> roots;
  const fs::path binary = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    roots.push_back(binary.parent_path().parent_path().parent_path());
    roots.push_back(binary.parent_path().parent_path() / "share" / "carrot");
  }
  roots.push_back(kSourceDir);
  for (const fs::path& root : roots) {
    const fs::path candidate = root / relative;
    if (fs::exists(candidate, error)) return candidate;
  }
  return relative;
}

}  // namespace carrot
