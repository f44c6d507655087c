#include "io/memory_budget.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace agrimap::io {
namespace {

std::string gigabytes(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GB", static_cast<double>(bytes) / 1e9);
  return buf;
}

std::string grouped(std::uint64_t n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3)
    s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

}  // namespace

std::optional<std::uint64_t> available_memory() {
  std::optional<std::uint64_t> mem, swap;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kb = 0;
    if (!(fields >> key >> kb)) continue;
    if (key == "MemAvailable:") mem = kb * 1024;
    if (key == "SwapFree:") swap = kb * 1024;
  }
  if (!mem) return std::nullopt;
  return *mem + swap.value_or(0);
}

Status check_memory(const std::string& path, std::uint64_t points, std::uint64_t needed,
                    std::optional<std::uint64_t> available) {
  if (!available || needed <= *available) return {};
  return Error{path + ": its " + grouped(points) + " points need about " + gigabytes(needed) +
               " in memory and " + gigabytes(*available) +
               " is available: agrimap holds a cloud in memory whole (reading it in tiles is "
               "not built yet); split or thin the file first, or close other programs"};
}

}  // namespace agrimap::io
