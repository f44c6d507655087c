// libFuzzer harness: MCAP open (summary and linear scan) and reading every message.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "io/ros2/ros2_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agrimap::io::fuzz::write_input(data, size, ".mcap");
  auto ds = agrimap::io::open_mcap(path);
  if (!ds.ok()) return 0;
  agrimap::pipeline::Context ctx;
  for (const auto& s : (*ds)->streams()) {
    for (std::size_t i = 0; i < s.count && i < 1000; ++i) (void)(*ds)->read(s.name, i, ctx);
  }
  return 0;
}
