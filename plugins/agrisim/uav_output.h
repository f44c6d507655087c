// Writes a simulated UAV survey and its references into a folder, atomically file by file.
#pragma once

#include <nlohmann/json.hpp>

#include "pipeline/exportable.h"
#include "uav.h"

namespace agrimap::agrisim {

// uav.las, poles.csv, labels.tif, lanes.geojson, scene.json.
agrimap::pipeline::ExportablePtr make_uav_exportable(UavScene scene);

// The scene description (configuration, counts, legends, file list).
nlohmann::json describe_uav(const UavScene& scene);

}  // namespace agrimap::agrisim
