#include "pipeline/product.h"

#include <cxxabi.h>

#include <cstdlib>

namespace agrimap::pipeline {

std::string Product::type_name() const {
  int status = 0;
  char* readable = abi::__cxa_demangle(type_.c_str(), nullptr, nullptr, &status);
  std::string out = status == 0 && readable ? readable : type_;
  std::free(readable);
  return out;
}

}  // namespace agrimap::pipeline
