#include "run/run_export.h"

#include <nlohmann/json.hpp>

#include <filesystem>

#include "io/export.h"
#include "pipeline/exportable.h"
#include "pipeline/param_json.h"

namespace agrimap::run {

io::ExportProvenance make_provenance(const pipeline::PipelineDef& def,
                                     const pipeline::ParamValues& values,
                                     const std::map<std::string, std::string>& input_hashes) {
  io::ExportProvenance p;
  p.pipeline = def.id + "@" + std::to_string(def.version);
  p.parameters_json = pipeline::values_to_json(values).dump();
  p.input_hashes = input_hashes;
  return p;
}

Expected<std::vector<std::string>> export_product(const pipeline::Product& product,
                                                  const std::string& name, const std::string& dir,
                                                  const io::ExportProvenance& provenance,
                                                  pipeline::Context& ctx) {
  if (const auto* e = product.get<pipeline::ExportablePtr>()) return (*e)->write(dir, ctx);
  auto paths = io::export_product_files(product, name, dir, provenance);
  if (!paths.ok()) return Error{paths.error()};
  std::vector<std::string> files;
  for (const auto& p : *paths) files.push_back(std::filesystem::path(p).filename().string());
  return files;
}

}  // namespace agrimap::run
