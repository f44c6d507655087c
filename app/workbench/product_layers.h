// Shows a session's products in the 3D view: every product holding a PointCloudFrame
// becomes a cloud layer named after the product, every Trajectory a polyline. A layer is
// rebuilt only when its product's cache key changed. New layers of the pipeline's result
// products start visible (and hide the file's "input" layer the first time); intermediate
// products start hidden, so that the result is not buried under its own inputs.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "pipeline/product.h"

namespace agrimap::render {
class VtkView;
}

namespace agrimap::workbench {

class ProductLayers {
 public:
  explicit ProductLayers(render::VtkView& view) : view_(view) {}
  // Adds or replaces layers for the products in `products`; layers of products that are no
  // longer there stay, so the last result remains on screen while a re-run catches up.
  void show(const pipeline::ProductMap& products, const std::vector<std::string>& shown);
  void clear();  // forgets (and removes) every layer this class made
  std::size_t layer_count() const { return keys_.size(); }

 private:
  render::VtkView& view_;
  std::map<std::string, std::uint64_t> keys_;  // layer id -> product key it shows
  bool input_hidden_ = false;                  // "input" was hidden for a result once
};

}  // namespace agrimap::workbench
