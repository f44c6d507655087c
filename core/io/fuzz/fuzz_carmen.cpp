// libFuzzer harness: the CARMEN log parser (plain text; gzip is zlib's business).
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "io/laser_logs/carmen_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agrimap::io::fuzz::write_input(data, size, ".log");
  (void)agrimap::io::read_carmen_log(path);
  return 0;
}
