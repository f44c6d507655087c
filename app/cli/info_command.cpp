// `agrimap-cli info FILE [--json]`: what a recording holds, read from its index where the
// format has one (bags), without decoding every message. Clouds are summarised from their
// first message. JSON layout:
//   {"path", "format", "streams": [{"name", "type", "count", "readable", "first_stamp",
//    "last_stamp", "rate_hz" (null when undefined), "cloud": {"points", "fields",
//    "min": [x,y,z], "max": [x,y,z]} (PointCloud2 streams only)}],
//    "las": {"version", "point_format", "points", "record_length", "min", "max" (CRS units),
//            "crs": {"name", "epsg" (null when none), "wkt", "linear_unit", "unit_in_metres"
//                    (null when geographic), "source"} or null,
//            "extra_bytes": [{"name", "type", "size", "offset", "scale", "value_offset",
//                             "no_data" (null when none), "description"}],
//            "warnings": [...]} (LAS files only)}
// docs/file-formats.md documents every key.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "commands.h"
#include "io/dataset.h"
#include "io/las/las_dataset.h"
#include "model/cloud.h"

namespace agrimap::cli {
namespace {

// Messages per second over the stream's span; null for fewer than two or one instant.
nlohmann::json rate_of(const io::StreamInfo& s) {
  const double span = s.last_stamp - s.first_stamp;
  if (s.count < 2 || !(span > 0.0)) return nullptr;
  return static_cast<double>(s.count - 1) / span;
}

// Point count, fields and axis-aligned bounds [m] of the stream's first cloud.
nlohmann::json cloud_summary(io::Dataset& ds, const io::StreamInfo& s, std::string* error) {
  pipeline::Context ctx;
  auto p = ds.read(s.name, 0, ctx);
  if (!p.ok()) {
    *error = p.error();
    return nullptr;
  }
  const auto* frame = p->get<PointCloudFrame>();
  if (!frame || !frame->cloud) return nullptr;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  for (const auto& q : *frame->cloud) {
    const float v[3] = {q.x, q.y, q.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
  }
  nlohmann::json j{{"points", frame->cloud->size()}, {"fields", frame->fields}};
  if (!frame->cloud->empty()) {
    j["min"] = {lo[0], lo[1], lo[2]};
    j["max"] = {hi[0], hi[1], hi[2]};
  }
  return j;
}

nlohmann::json or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json las_json(const io::LasHeader& h) {
  nlohmann::json crs = nullptr;
  if (h.crs) {
    crs = {{"name", h.crs->name},
           {"epsg", h.crs->geo.epsg > 0 ? nlohmann::json(h.crs->geo.epsg) : nullptr},
           {"wkt", h.crs->geo.wkt},
           {"linear_unit", h.crs->linear_unit},
           {"unit_in_metres", or_null(h.crs->unit_in_metres)},
           {"source", h.crs->source}};
  }
  nlohmann::json extra = nlohmann::json::array();
  for (const auto& f : h.extra_fields) {
    extra.push_back({{"name", f.name},
                     {"type", f.type_name},
                     {"size", f.size},
                     {"offset", f.offset},
                     {"scale", f.scale},
                     {"value_offset", f.value_offset},
                     {"no_data", f.no_data ? nlohmann::json(*f.no_data) : nullptr},
                     {"description", f.description}});
  }
  return {{"version", std::to_string(h.version_major) + "." + std::to_string(h.version_minor)},
          {"point_format", h.point_format},
          {"points", h.point_count},
          {"record_length", h.record_length},
          {"min", {h.min.x(), h.min.y(), h.min.z()}},
          {"max", {h.max.x(), h.max.y(), h.max.z()}},
          {"crs", crs},
          {"extra_bytes", extra},
          {"warnings", h.warnings}};
}

void print_las(const nlohmann::json& l) {
  std::cout << "  LAS " << l["version"].get<std::string>() << ", point format "
            << l["point_format"].get<int>() << ", " << l["points"].get<std::uint64_t>()
            << " points, bounds " << l["min"].dump() << " .. " << l["max"].dump() << "\n";
  if (l["crs"].is_null()) {
    std::cout << "  CRS: none\n";
  } else {
    const auto& c = l["crs"];
    std::cout << "  CRS: " << c["name"].get<std::string>()
              << (c["epsg"].is_null() ? "" : " (EPSG:" + std::to_string(c["epsg"].get<int>()) + ")")
              << ", unit " << c["linear_unit"].get<std::string>() << ", from "
              << c["source"].get<std::string>() << "\n";
  }
  for (const auto& f : l["extra_bytes"]) {
    std::cout << "  extra bytes: " << f["name"].get<std::string>() << " "
              << f["type"].get<std::string>() << " at byte " << f["offset"].get<std::size_t>()
              << ", scale " << f["scale"].get<double>() << ", offset "
              << f["value_offset"].get<double>() << "\n";
  }
  for (const auto& w : l["warnings"]) std::cout << "  warning: " << w.get<std::string>() << "\n";
}

void print_text(const nlohmann::json& info) {
  std::cout << info["path"].get<std::string>()
            << "\n  format: " << info["format"].get<std::string>() << "\n";
  if (info.contains("las")) print_las(info["las"]);
  for (const auto& s : info["streams"]) {
    char line[512];
    const double rate = s["rate_hz"].is_null() ? 0.0 : s["rate_hz"].get<double>();
    std::snprintf(line, sizeof(line), "  %-32s %-22s %8zu msgs  %.3f .. %.3f s  %s",
                  s["name"].get<std::string>().c_str(), s["type"].get<std::string>().c_str(),
                  s["count"].get<std::size_t>(), s["first_stamp"].get<double>(),
                  s["last_stamp"].get<double>(),
                  s["rate_hz"].is_null() ? "-" : (std::to_string(rate) + " Hz").c_str());
    std::cout << line << (s["readable"].get<bool>() ? "" : "  (listed only)") << "\n";
    if (s.contains("cloud") && !s["cloud"].is_null()) {
      const auto& c = s["cloud"];
      std::cout << "    first cloud: " << c["points"].get<std::size_t>() << " points, fields";
      for (const auto& f : c["fields"]) std::cout << " " << f.get<std::string>();
      if (c.contains("min"))
        std::cout << ", bounds " << c["min"].dump() << " .. " << c["max"].dump();
      std::cout << "\n";
    }
  }
}

int info_command(const std::string& path, bool json) {
  auto ds = io::open_dataset(path);
  if (!ds.ok()) return print_error(ds.error()), 2;
  nlohmann::json streams = nlohmann::json::array();
  for (const auto& s : (*ds)->streams()) {
    nlohmann::json j{{"name", s.name},
                     {"type", s.type},
                     {"count", s.count},
                     {"readable", s.readable},
                     {"first_stamp", s.first_stamp},
                     {"last_stamp", s.last_stamp},
                     {"rate_hz", rate_of(s)}};
    if (s.type == "PointCloud2" && s.readable && s.count > 0) {
      std::string error;
      j["cloud"] = cloud_summary(**ds, s, &error);
      if (!error.empty()) return print_error(error), 2;
    }
    streams.push_back(std::move(j));
  }
  nlohmann::json info{{"path", path}, {"format", (*ds)->format()}, {"streams", streams}};
  if (const auto* las = dynamic_cast<const io::LasDataset*>(ds->get())) {
    // Cloud bounds above are relative to the LAS min corner; these are in CRS units.
    info["las"] = las_json(las->header());
  }
  if (json) {
    std::cout << info.dump(2) << "\n";
  } else {
    print_text(info);
  }
  return 0;
}

}  // namespace

Subcommand add_info_command(CLI::App& app) {
  struct Options {
    std::string path;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("info", "Describe a recording: format, streams, counts, rates");
  cmd->add_option("file", o->path, "Recording (.bag .pcd .ply .bin .las .log.gz .dat)")->required();
  cmd->add_flag("--json", o->json, "Machine-readable output");
  return {cmd, [o] { return info_command(o->path, o->json); }};
}

}  // namespace agrimap::cli
