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

// The format selection of a run (`agrimap-cli run --formats`, a project's "formats", the
// export dialog's ticks): each item is FORMAT, written for every product that has it, or
// PRODUCT.FORMAT; a product named by any PRODUCT.FORMAT item gets exactly those. No items:
// every format of every product. Checks that each format is one of io::export_format_names()
// and each product one of `exports`; errors read "--formats 'tiff': unknown format (did you
// mean 'tif'?) (valid: pcd, ...)".
Status check_formats(const std::vector<std::string>& items,
                     const std::vector<std::string>& exports);
// The format names `items` choose for product `name` (of `product`'s type); empty when the
// items choose every format. `none_chosen` is set when items are given but none applies (the
// product is then not written).
std::vector<std::string> formats_for(const std::vector<std::string>& items, const std::string& name,
                                     const pipeline::Product& product, bool* none_chosen);

// Writes `product` as `name` into `dir` (which exists): a pipeline::ExportablePtr writes its
// own files (`ctx` receives its log; format items naming it are an error), anything else goes
// through io::export_product_files with `provenance` and the formats `items` choose. Returns
// the files written, relative to `dir`, the main file first; none when no format applies.
Expected<std::vector<std::string>> export_product(const pipeline::Product& product,
                                                  const std::string& name, const std::string& dir,
                                                  const io::ExportProvenance& provenance,
                                                  pipeline::Context& ctx,
                                                  const std::vector<std::string>& items = {});

}  // namespace agrimap::run
