#include "run/run_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "io/export.h"
#include "pipeline/exportable.h"
#include "pipeline/param_json.h"
#include "pipeline/suggest.h"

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

namespace {

// "PRODUCT.FORMAT" -> {"PRODUCT", "FORMAT"}; "FORMAT" -> {"", "FORMAT"}.
std::pair<std::string, std::string> split_item(const std::string& item) {
  const auto dot = item.rfind('.');
  if (dot == std::string::npos) return {"", item};
  return {item.substr(0, dot), item.substr(dot + 1)};
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

Status check_formats(const std::vector<std::string>& items,
                     const std::vector<std::string>& exports) {
  const auto& known = io::export_format_names();
  for (const auto& item : items) {
    const auto [product, format] = split_item(item);
    if (std::find(known.begin(), known.end(), format) == known.end()) {
      return Error{"--formats '" + item + "': unknown format '" + format + "'" +
                   pipeline::did_you_mean(format, known) + " (valid: " + joined(known) + ")"};
    }
    if (split_item(item).first.empty() && item.find('.') != std::string::npos) {
      return Error{"--formats '" + item + "': expected FORMAT or PRODUCT.FORMAT"};
    }
    if (!product.empty() && std::find(exports.begin(), exports.end(), product) == exports.end()) {
      return Error{"--formats '" + item + "': '" + product + "' is not exported" +
                   pipeline::did_you_mean(product, exports) + " (exports: " + joined(exports) +
                   ")"};
    }
  }
  return {};
}

std::vector<std::string> formats_for(const std::vector<std::string>& items, const std::string& name,
                                     const pipeline::Product& product, bool* none_chosen) {
  *none_chosen = false;
  if (items.empty()) return {};
  std::vector<std::string> own, general;
  for (const auto& item : items) {
    const auto [p, format] = split_item(item);
    if (p == name) own.push_back(format);
    if (p.empty()) general.push_back(format);
  }
  if (!own.empty()) return own;
  std::vector<std::string> chosen;
  for (const auto& f : io::export_formats(product)) {
    if (std::find(general.begin(), general.end(), f.name) != general.end()) {
      chosen.push_back(f.name);
    }
  }
  *none_chosen = chosen.empty() && !product.get<pipeline::ExportablePtr>();
  return chosen;
}

Expected<std::vector<std::string>> export_product(const pipeline::Product& product,
                                                  const std::string& name, const std::string& dir,
                                                  const io::ExportProvenance& provenance,
                                                  pipeline::Context& ctx,
                                                  const std::vector<std::string>& items) {
  bool none_chosen = false;
  const auto formats = formats_for(items, name, product, &none_chosen);
  if (none_chosen) return std::vector<std::string>{};
  if (const auto* e = product.get<pipeline::ExportablePtr>()) {
    if (!formats.empty()) {
      return Error{"product '" + name + "' writes its own files: --formats '" + name + "." +
                   formats[0] + "' does not apply to it"};
    }
    return (*e)->write(dir, ctx);
  }
  auto paths = io::export_product_files(product, name, dir, provenance, formats);
  if (!paths.ok()) return Error{paths.error()};
  std::vector<std::string> files;
  for (const auto& p : *paths) files.push_back(std::filesystem::path(p).filename().string());
  return files;
}

}  // namespace agrimap::run
