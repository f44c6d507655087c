// libFuzzer harness: the LAS header and point reader.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "io/las/las_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = agrimap::io::fuzz::write_input(data, size, ".las");
  (void)agrimap::io::read_las_header(path);
  (void)agrimap::io::read_las(path);
  return 0;
}
