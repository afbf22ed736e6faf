#pragma once
// Files a user keeps (datasets, checkpoints, results) are written to a temporary sibling and
// renamed into place, so a killed job never leaves a half-written file under the final name.
#include <filesystem>
#include <string>

#include "carrot/core/status.h"

namespace carrot {

// Writes `contents` to `path` atomically; creates parent folders.
Status WriteFileAtomically(const std::filesystem::path& path, const std::string& contents);

// Temporary sibling name used while writing `path`.
std::filesystem::path TemporarySibling(const std::filesystem::path& path);

// Renames `temporary` onto `path` (atomic on POSIX within one file system).
Status CommitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& path);

}  // namespace carrot
