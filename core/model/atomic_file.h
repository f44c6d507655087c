// Write-then-rename, so that a failed save never destroys the previous file. In the model
// layer because model types (trajectories) save themselves; io re-exports it.
#pragma once

#include <functional>
#include <string>

#include "model/expected.h"

namespace agrimap {

// Calls `write(tmp_path)` for a temporary path beside `path`, then renames it over `path`.
// On any failure the temporary file is removed and `path` is left as it was.
Status write_atomically(const std::string& path,
                        const std::function<Status(const std::string& tmp_path)>& write);
// Convenience for text and binary blobs.
Status write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace agrimap
