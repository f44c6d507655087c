// A cheap content key for large recordings: the full-file hash of pipeline/hash.h would read
// every byte of a 1 GB bag just to open it, which the lazy readers must not do.
#pragma once

#include <cstdint>
#include <string>

#include "model/expected.h"

namespace agrimap::io {

// XXH3 over the file size plus its first and last MiB (a bag's header and its index, a log's
// first and last lines). Files up to 2 MiB are hashed whole. An error names the file.
Expected<std::uint64_t> quick_file_key(const std::string& path);

}  // namespace agrimap::io
