#include "render/cloud_layer.h"

#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "io/cloud/point_fields.h"
#include "render/point_budget.h"

namespace agrimap::render {
namespace {

// Polydata over the first `n` entries of the shared arrays; VTK does not own the memory
// (save = 1), the CloudLayer that holds the full arrays outlives it.
vtkSmartPointer<vtkPolyData> prefix_polydata(vtkFloatArray* xyz, vtkUnsignedCharArray* rgb,
                                             vtkIdTypeArray* ids, std::size_t n) {
  const auto count = static_cast<vtkIdType>(n);
  auto xyz_view = vtkSmartPointer<vtkFloatArray>::New();
  xyz_view->SetNumberOfComponents(3);
  auto rgb_view = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb_view->SetNumberOfComponents(3);
  rgb_view->SetName("rgb");
  auto ids_view = vtkSmartPointer<vtkIdTypeArray>::New();
  if (count > 0) {
    xyz_view->SetArray(xyz->GetPointer(0), 3 * count, 1);
    rgb_view->SetArray(rgb->GetPointer(0), 3 * count, 1);
    ids_view->SetArray(ids->GetPointer(0), count, 1);
  }
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->InsertNextValue(0);
  if (count > 0) offsets->InsertNextValue(count);  // one poly-vertex cell of all points
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, ids_view);

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(xyz_view);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->GetPointData()->SetScalars(rgb_view);
  return poly;
}

vtkSmartPointer<vtkActor> point_actor(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();  // the RGB bytes are colours, not values to map
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetRepresentationToPoints();
  actor->GetProperty()->LightingOff();  // points have no normals; keep the map's colours
  return actor;
}

// The legend of a field: its name, unit and origin, and the values drawn where a ramp
// does not explain them (a categorical or a constant field).
void field_legend(const ScalarField& f, const std::vector<std::uint32_t>& order, LegendSpec* spec) {
  spec->title = f.name;
  if (!f.unit.empty()) spec->title += " [" + f.unit + "]";
  if (f.origin != 0.0) {
    std::ostringstream origin;
    origin.precision(12);
    origin << f.origin;
    spec->note = "since " + origin.str();
  }
  if (!f.categorical && spec->range.hi > spec->range.lo) return;
  std::vector<float> seen;
  for (std::uint32_t i : order) {
    const float v = f.values[i];
    if (!std::isfinite(v) || std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
    seen.push_back(v);
    if (seen.size() > 12) break;  // the 13th says "more"
  }
  std::sort(seen.begin(), seen.end());
  spec->values = std::move(seen);
}

}  // namespace

CloudLayer::CloudLayer(std::shared_ptr<const Cloud> cloud, ColorMode mode, Rgb8 solid,
                       float point_px, std::shared_ptr<const PointColours> rgb,
                       std::shared_ptr<const PointColours> classes)
    : cloud_(cloud ? std::move(cloud) : std::make_shared<const Cloud>()),
      rgb_colours_(rgb && rgb->size() == cloud_->size() && !rgb->empty() ? std::move(rgb)
                                                                         : nullptr),
      class_colours_(classes && classes->size() == cloud_->size() && !classes->empty()
                         ? std::move(classes)
                         : nullptr),
      mode_(mode),
      solid_(solid) {
  // A mode carried over from the layer this one replaces may need colours it lacks; a field
  // comes with carry_over(), after the source is set.
  if (mode == ColorMode::kRgb && !rgb_colours_) mode_ = ColorMode::kHeight;
  if (mode == ColorMode::kClass && !class_colours_) mode_ = ColorMode::kHeight;
  if (mode == ColorMode::kField) mode_ = ColorMode::kHeight;
  build_arrays();
  set_point_size(point_px);
  apply_visibility();
}

void CloudLayer::build_arrays() {
  const Cloud& c = *cloud_;
  if (full_actor_) subset_ = std::min(subset_, c.size());
  order_ = shuffled_order(c.size());
  if (!hidden_.empty()) {
    order_.erase(
        std::remove_if(order_.begin(), order_.end(), [this](std::uint32_t i) { return !shows(i); }),
        order_.end());
  }
  count_ = order_.size();
  const auto n = static_cast<vtkIdType>(count_);
  xyz_ = vtkSmartPointer<vtkFloatArray>::New();
  xyz_->SetNumberOfComponents(3);
  xyz_->SetNumberOfTuples(n);
  rgb_ = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb_->SetNumberOfComponents(3);
  rgb_->SetNumberOfTuples(n);
  ids_ = vtkSmartPointer<vtkIdTypeArray>::New();
  ids_->SetNumberOfTuples(n);
  float* xyz = xyz_->GetPointer(0);
  vtkIdType* ids = ids_->GetPointer(0);
  for (vtkIdType k = 0; k < n; ++k) {
    const auto& p = c[order_[static_cast<std::size_t>(k)]];
    xyz[3 * k] = p.x;
    xyz[3 * k + 1] = p.y;
    xyz[3 * k + 2] = p.z;
    ids[k] = k;
  }
  full_ = prefix_polydata(xyz_, rgb_, ids_, count_);
  subset_data_ = prefix_polydata(xyz_, rgb_, ids_, subset_ < count_ ? subset_ : 0);
  if (!full_actor_) {
    full_actor_ = point_actor(full_);
    subset_actor_ = point_actor(subset_data_);
    actors_ = {full_actor_, subset_actor_};
    subset_ = count_;
  } else {
    vtkPolyDataMapper::SafeDownCast(full_actor_->GetMapper())->SetInputData(full_);
    vtkPolyDataMapper::SafeDownCast(subset_actor_->GetMapper())->SetInputData(subset_data_);
  }
  set_color_mode(mode_);
}

void CloudLayer::set_budget(std::size_t points) {
  points = std::min(points, count_);
  if (points == subset_) return;
  subset_ = points;
  // A subset as large as the cloud is never drawn: keep it empty rather than upload a
  // second full vertex buffer.
  subset_data_ = prefix_polydata(xyz_, rgb_, ids_, subset_ < count_ ? subset_ : 0);
  vtkPolyDataMapper::SafeDownCast(subset_actor_->GetMapper())->SetInputData(subset_data_);
  apply_visibility();
}

void CloudLayer::set_interactive(bool on) {
  interactive_ = on;
  apply_visibility();
}

std::size_t CloudLayer::drawn_points() const {
  if (!visible_) return 0;
  return uses_subset() ? subset_ : count_;
}

bool CloudLayer::bounds(double out[6]) const {
  if (count_ == 0) return false;
  full_->GetBounds(out);
  return true;
}

void CloudLayer::set_point_size(float px) {
  full_actor_->GetProperty()->SetPointSize(px * point_scale_);
  subset_actor_->GetProperty()->SetPointSize(px * point_scale_);
}

bool CloudLayer::set_color_mode(ColorMode mode) {
  if (mode == ColorMode::kRgb && !rgb_colours_) return false;
  if (mode == ColorMode::kClass && !class_colours_) return false;
  if (mode == ColorMode::kField && !field_) return false;
  mode_ = mode;
  legend_.reset();
  const std::vector<std::uint8_t> colors = cloud_colors(*cloud_, order_, mode, solid_, sources());
  std::copy(colors.begin(), colors.end(), rgb_->GetPointer(0));
  // The polydata hold views of these bytes, not rgb_ itself: mark each view modified so
  // that both mappers upload the new colours.
  rgb_->Modified();
  if (full_) full_->GetPointData()->GetScalars()->Modified();
  if (subset_data_) subset_data_->GetPointData()->GetScalars()->Modified();
  return true;
}

std::optional<LegendSpec> CloudLayer::legend() const {
  if (legend_) return legend_;
  const ResolvedMode r = resolve_mode(*cloud_, mode_, sources());
  if (r.mode == ColorMode::kSolid || r.mode == ColorMode::kRgb) return std::nullopt;
  LegendSpec spec{r.mode, r.range, {}, {}, {}, {}};
  if (r.mode == ColorMode::kClass) {
    for (const auto& [code, n] : class_counts()) {
      if (!hidden_mask_[code]) spec.classes.push_back(code);
    }
  }
  if (r.mode == ColorMode::kField) field_legend(*field_, order_, &spec);
  legend_ = spec;
  return legend_;
}

bool CloudLayer::set_color_field(const std::string& name) {
  if (!source_ || !source_->cloud || source_->cloud->size() != cloud_->size()) return false;
  auto values = io::point_field_values(*source_, name);
  if (!values) return false;
  field_ = std::make_shared<const ScalarField>(
      ScalarField{values->field.name, values->field.unit, values->field.categorical,
                  std::move(values->values), values->origin});
  field_name_ = name;
  return set_color_mode(ColorMode::kField);
}

std::vector<std::string> CloudLayer::field_names() const {
  std::vector<std::string> out;
  if (!source_ || !source_->cloud || source_->cloud->size() != cloud_->size()) return out;
  for (const auto& f : io::point_fields(*source_)) out.push_back(f.name);
  return out;
}

bool CloudLayer::set_hidden_classes(std::vector<std::uint8_t> hidden) {
  if (!class_colours_ || !source_ || source_->labels.size() != cloud_->size()) return false;
  std::sort(hidden.begin(), hidden.end());
  hidden.erase(std::unique(hidden.begin(), hidden.end()), hidden.end());
  if (hidden == hidden_) return true;
  hidden_ = std::move(hidden);
  hidden_mask_.fill(false);
  for (std::uint8_t c : hidden_) hidden_mask_[c] = true;
  build_arrays();
  apply_visibility();
  return true;
}

std::vector<std::pair<std::uint8_t, std::size_t>> CloudLayer::class_counts() const {
  std::vector<std::pair<std::uint8_t, std::size_t>> out;
  if (!source_ || source_->labels.size() != cloud_->size()) return out;
  std::array<std::size_t, 256> n{};
  for (std::uint8_t code : source_->labels) ++n[code];
  for (std::size_t c = 0; c < n.size(); ++c) {
    if (n[c]) out.emplace_back(static_cast<std::uint8_t>(c), n[c]);
  }
  return out;
}

bool CloudLayer::shows(std::size_t i) const {
  return hidden_.empty() || !source_ || i >= source_->labels.size() ||
         !hidden_mask_[source_->labels[i]];
}

void CloudLayer::carry_over(const Layer& old) {
  const auto* prev = dynamic_cast<const CloudLayer*>(&old);
  if (!prev) return;
  if (!prev->hidden_.empty()) set_hidden_classes(prev->hidden_);
  if (prev->mode_ == ColorMode::kField && !prev->field_name_.empty()) {
    set_color_field(prev->field_name_);
  }
}

void CloudLayer::apply_visibility() {
  full_actor_->SetVisibility(visible_ && !uses_subset());
  subset_actor_->SetVisibility(visible_ && uses_subset());
}

}  // namespace agrimap::render
