#include "workbench/product_layers.h"

#include <QColor>
#include <algorithm>
#include <vector>

#include "model/cloud.h"
#include "model/trajectory.h"
#include "render/vtk_view.h"

namespace agrimap::workbench {

void ProductLayers::show(const pipeline::ProductMap& products,
                         const std::vector<std::string>& shown) {
  for (const auto& [name, product] : products) {
    auto known = keys_.find(name);
    if (known != keys_.end() && known->second == product.key() && view_.has_layer(name)) continue;
    const bool is_new = !view_.has_layer(name);
    if (auto frame = product.shared<PointCloudFrame>()) {
      if (!frame->cloud) continue;
      view_.set_cloud_layer(name, frame, render::default_color_mode(*frame));
    } else if (const auto* trajectory = product.get<Trajectory>()) {
      std::vector<Eigen::Vector3d> points;
      points.reserve(trajectory->size());
      for (const auto& pose : trajectory->poses) points.push_back(pose.position());
      view_.set_polyline_layer(name, points, QColor(255, 80, 80));
    } else {
      continue;
    }
    keys_[name] = product.key();
    if (!is_new) continue;  // a replaced layer keeps the visibility the user gave it
    const bool result = std::find(shown.begin(), shown.end(), name) != shown.end();
    view_.set_layer_visible(name, result);
    if (result && !input_hidden_) {
      view_.set_layer_visible("input", false);
      input_hidden_ = true;
    }
  }
}

void ProductLayers::clear() {
  for (const auto& [name, key] : keys_) view_.remove_layer(name);
  keys_.clear();
  input_hidden_ = false;
}

}  // namespace agrimap::workbench
