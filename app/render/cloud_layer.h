// Internal: a point cloud drawn as vertices, with a precomputed random subset for
// interactive frames. Points are stored once in shuffled order, so the subset is a prefix
// of the same arrays (no copy) and only its small vertex buffer is uploaded again when the
// budget changes.
#pragma once

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/cloud.h"
#include "model/point_types.h"
#include "render/cloud_colors.h"
#include "render/layer.h"

namespace agrimap::render {

class CloudLayer : public Layer {
 public:
  // `cloud` points are drawn in their own frame as world coordinates [m]; `solid` is used
  // for ColorMode::kSolid only, `rgb` (one colour per point, or null) for kRgb.
  CloudLayer(std::shared_ptr<const Cloud> cloud, ColorMode mode, Rgb8 solid, float point_px,
             std::shared_ptr<const PointColours> rgb = nullptr,
             std::shared_ptr<const PointColours> classes = nullptr);

  std::size_t point_count() const override { return count_; }
  void set_budget(std::size_t points) override;
  void set_interactive(bool on) override;
  std::size_t drawn_points() const override;
  bool bounds(double out[6]) const override;
  void set_point_size(float px) override;
  // kRgb (kClass) on a layer without colours (classes) is refused (false, mode unchanged).
  bool set_color_mode(ColorMode mode) override;
  bool has_rgb() const override { return rgb_colours_ != nullptr; }
  bool has_classes() const override { return class_colours_ != nullptr; }
  std::optional<ColorMode> color_mode() const override { return mode_; }
  std::optional<LegendSpec> legend() const override;
  // Colours by the source frame's field `name` (io/cloud/point_fields.h); false, mode
  // unchanged, when the source has no such field.
  bool set_color_field(const std::string& name);
  const std::string& color_field() const { return field_name_; }
  // The fields set_color_field() can use (empty without a source frame).
  std::vector<std::string> field_names() const;
  // Draws only the points whose class (the source's labels) is not in `hidden`; picking skips
  // the others. Ignored (false) for a layer without classes.
  bool set_hidden_classes(std::vector<std::uint8_t> hidden);
  const std::vector<std::uint8_t>& hidden_classes() const { return hidden_; }
  // The classes of the source's points, ascending, with their point counts.
  std::vector<std::pair<std::uint8_t, std::size_t>> class_counts() const;
  // Whether point `i` of the cloud is drawn (its class is not hidden).
  bool shows(std::size_t i) const;
  // Takes over what the user chose on the layer this one replaces (field, hidden classes).
  void carry_over(const Layer& old) override;
  // The frame the cloud came from, for the attributes of a picked point and the classes of
  // the legend (null when the layer was made from a bare cloud).
  void set_source(std::shared_ptr<const PointCloudFrame> frame) { source_ = std::move(frame); }
  const std::shared_ptr<const PointCloudFrame>& source() const { return source_; }
  const std::shared_ptr<const Cloud>& cloud() const { return cloud_; }

 protected:
  void apply_visibility() override;

 private:
  bool uses_subset() const { return interactive_ && subset_ < count_; }
  // Fills the vertex arrays with the shown points in shuffled order and rebuilds both
  // polydata (construction, and a change of the hidden classes).
  void build_arrays();
  ColourSources sources() const { return {rgb_colours_.get(), class_colours_.get(), field_.get()}; }

  std::shared_ptr<const PointCloudFrame> source_;
  mutable std::optional<LegendSpec> legend_;  // cached for mode_
  std::shared_ptr<const Cloud> cloud_;        // kept for recolouring; shared with the products
  std::shared_ptr<const PointColours> rgb_colours_;    // null, or one per point of cloud_
  std::shared_ptr<const PointColours> class_colours_;  // null, or one per point of cloud_
  std::shared_ptr<const ScalarField> field_;           // for kField, one value per point
  std::string field_name_;
  std::vector<std::uint8_t> hidden_;  // classes not drawn, ascending
  std::array<bool, 256> hidden_mask_{};
  std::vector<std::uint32_t> order_;  // cloud index of each drawn point (shuffled)
  ColorMode mode_;
  Rgb8 solid_;
  std::size_t count_ = 0;
  std::size_t subset_ = 0;  // points drawn while interacting
  bool interactive_ = false;
  // Full arrays, shuffled order; the subset's arrays point into these.
  vtkSmartPointer<vtkFloatArray> xyz_;
  vtkSmartPointer<vtkUnsignedCharArray> rgb_;
  vtkSmartPointer<vtkIdTypeArray> ids_;  // 0..n-1: connectivity of one poly-vertex cell
  vtkSmartPointer<vtkPolyData> full_;
  vtkSmartPointer<vtkPolyData> subset_data_;
  vtkSmartPointer<vtkActor> full_actor_;
  vtkSmartPointer<vtkActor> subset_actor_;
};

}  // namespace agrimap::render
