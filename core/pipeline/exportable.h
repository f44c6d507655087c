// A product that writes itself: simulated recordings, report bundles and other composite
// results whose files only their plugin knows how to lay out. Steps output an ExportablePtr;
// `agrimap-cli run` and the workbench's export call write().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/expected.h"
#include "pipeline/context.h"

namespace agrimap::pipeline {

class Exportable {
 public:
  virtual ~Exportable() = default;
  // Writes the files into `dir` (which exists) and returns their names; every file is
  // written atomically, so a failure leaves earlier versions in place.
  virtual Expected<std::vector<std::string>> write(const std::string& dir, Context& ctx) const = 0;
  virtual std::size_t bytes() const { return sizeof(*this); }
};

using ExportablePtr = std::shared_ptr<const Exportable>;

inline std::size_t product_bytes(const ExportablePtr& e) { return e ? e->bytes() : 0; }

}  // namespace agrimap::pipeline
