// Writing a run's products: one function for every product, whether core/io writes it by
// type or it is a plugin's own Exportable; and the provenance that goes into the files.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/provenance.h"
#include "model/expected.h"
#include "pipeline/context.h"
#include "pipeline/param.h"
#include "pipeline/pipeline.h"
#include "pipeline/product.h"

namespace agrimap::run {

// The provenance of a run of `def` with `values` on inputs given as path -> "xxh3:..." hash.
io::ExportProvenance make_provenance(const pipeline::PipelineDef& def,
                                     const pipeline::ParamValues& values,
                                     const std::map<std::string, std::string>& input_hashes);

// Writes `product` as `name` into `dir` (which exists): a pipeline::ExportablePtr writes its
// own files (`ctx` receives its log), anything else goes through io::export_product_files
// with `provenance`. Returns the files written, relative to `dir`, the main file first.
Expected<std::vector<std::string>> export_product(const pipeline::Product& product,
                                                  const std::string& name, const std::string& dir,
                                                  const io::ExportProvenance& provenance,
                                                  pipeline::Context& ctx);

}  // namespace agrimap::run
