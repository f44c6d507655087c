// Writes a pipeline product to a file chosen by its type: clouds to PCD, laser scans to a
// one-message ROS 1 bag (topic /scan). Every writer is
// atomic (temporary file + rename).
#pragma once

#include <string>

#include "model/expected.h"
#include "pipeline/product.h"

namespace agrimap::io {

// Writes `product` into `dir` as `<name>.<ext>` and returns the path written; an error
// names the product when its type has no writer.
Expected<std::string> export_product(const pipeline::Product& product, const std::string& name,
                                     const std::string& dir);

}  // namespace agrimap::io
