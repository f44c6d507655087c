// Reading a file whose points do not fit in memory does not end in an exception on Linux: the
// allocation succeeds (overcommit) and the kernel's OOM killer ends the process once the pages
// are touched, so nothing is said and an unsaved session is lost. Readers that know how many
// points a file holds compare what they will allocate with the memory available first, and
// refuse with the figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "model/expected.h"

namespace agrimap::io {

// [bytes] the kernel can still give: MemAvailable + SwapFree of /proc/meminfo (what is beyond
// it cannot be had; a container's cgroup limit is not looked at, its page cache would make
// memory.current overstate the use); nullopt when /proc/meminfo is unreadable.
std::optional<std::uint64_t> available_memory();

// An error naming `path`, its `points` and both figures when `needed` [bytes] exceeds
// `available` (nullopt: unknown, never refused).
Status check_memory(const std::string& path, std::uint64_t points, std::uint64_t needed,
                    std::optional<std::uint64_t> available);

}  // namespace agrimap::io
