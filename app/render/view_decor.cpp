#include "render/view_decor.h"

#include <vtkAxesActor.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>

#include "render/camera_fit.h"

namespace agrimap::render {
namespace {

QString view_tr(const char* text) {
  return QCoreApplication::translate("agrimap::render::VtkView", text);
}

std::string format_length(double m) {
  if (m >= 1000) return QString::number(m / 1000, 'g', 3).toStdString() + " km";
  if (m >= 1) return QString::number(m, 'g', 3).toStdString() + " m";
  return QString::number(m * 100, 'g', 3).toStdString() + " cm";
}

QString ramp_title(ColorMode mode) {
  switch (mode) {
    case ColorMode::kIntensity:
      return QCoreApplication::translate("agrimap::render::VtkView", "intensity");
    case ColorMode::kScanTime:
      return QCoreApplication::translate("agrimap::render::VtkView", "time [s]");
    case ColorMode::kSubmap:
      return QCoreApplication::translate("agrimap::render::VtkView", "submap");
    default:
      return QCoreApplication::translate("agrimap::render::VtkView", "height [m]");
  }
}

// A filled unit square: the colour swatch of a class in the legend.
vtkSmartPointer<vtkPolyData> square() {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType quad[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, quad);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

void style_text(vtkTextProperty* t, int size) {
  t->SetFontSize(size);
  t->SetColor(0.85, 0.86, 0.88);
  t->SetBold(false);
  t->SetItalic(false);
  t->SetShadow(false);
}

}  // namespace

ViewDecor::ViewDecor(vtkRenderer* renderer, vtkRenderer* overlay,
                     vtkRenderWindowInteractor* interactor)
    : renderer_(renderer), overlay_(overlay), interactor_(interactor) {
  grid_ = vtkSmartPointer<vtkActor>::New();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  grid_->SetMapper(mapper);
  grid_->GetProperty()->SetColor(0.33, 0.35, 0.40);
  grid_->GetProperty()->LightingOff();
  grid_->PickableOff();
  grid_->VisibilityOff();
  renderer_->AddActor(grid_);
  grid_label_ = vtkSmartPointer<vtkTextActor>::New();
  style_text(grid_label_->GetTextProperty(), 13);
  grid_label_->SetPosition(110, 12);  // right of the axes marker
  grid_label_->VisibilityOff();
  overlay_->AddActor2D(grid_label_);

  ramp_ = vtkSmartPointer<vtkScalarBarActor>::New();
  ramp_->SetNumberOfLabels(5);
  ramp_->SetMaximumWidthInPixels(70);
  ramp_->SetMaximumHeightInPixels(260);
  ramp_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  ramp_->GetPositionCoordinate()->SetValue(0.84, 0.06);
  ramp_->SetWidth(0.15);
  ramp_->SetHeight(0.4);
  style_text(ramp_->GetLabelTextProperty(), 12);
  style_text(ramp_->GetTitleTextProperty(), 13);
  ramp_->UnconstrainedFontSizeOn();
  ramp_->DrawBackgroundOn();  // the labels stay readable over bright points
  ramp_->GetBackgroundProperty()->SetColor(0.09, 0.10, 0.12);
  ramp_->GetBackgroundProperty()->SetOpacity(0.75);
  ramp_->VisibilityOff();
  overlay_->AddActor2D(ramp_);
  ramp_title_ = vtkSmartPointer<vtkTextActor>::New();
  style_text(ramp_title_->GetTextProperty(), 13);
  ramp_title_->GetTextProperty()->SetJustificationToRight();  // a long field name grows leftwards
  ramp_title_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  ramp_title_->GetPositionCoordinate()->SetValue(0.985, 0.5);
  ramp_title_->VisibilityOff();
  overlay_->AddActor2D(ramp_title_);
  swatch_ = square();
  classes_ = vtkSmartPointer<vtkLegendBoxActor>::New();
  classes_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  classes_->GetPositionCoordinate()->SetValue(0.72, 0.05);
  classes_->GetPosition2Coordinate()->SetValue(0.27, 0.3);
  classes_->BorderOff();
  classes_->SetPadding(4);
  style_text(classes_->GetEntryTextProperty(), 12);
  classes_->VisibilityOff();
  overlay_->AddActor2D(classes_);
}

ViewDecor::~ViewDecor() {
  if (axes_) axes_->SetEnabled(0);
}

void ViewDecor::enable_axes() {
  if (axes_) return;
  auto axes = vtkSmartPointer<vtkAxesActor>::New();
  for (vtkCaptionActor2D* c : {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
                               axes->GetZAxisCaptionActor2D()}) {
    c->GetCaptionTextProperty()->SetFontSize(14);
    c->GetCaptionTextProperty()->ShadowOff();
  }
  axes_ = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
  axes_->SetOrientationMarker(axes);
  axes_->SetInteractor(interactor_);
  axes_->SetDefaultRenderer(renderer_);
  axes_->SetViewport(0.0, 0.0, 0.16, 0.22);
  axes_->SetEnabled(1);
  axes_->InteractiveOff();
}

void ViewDecor::fit_grid(const double b[6]) { build_grid(b); }

void ViewDecor::grow_grid(const double b[6]) {
  if (step_ > 0 && b[0] >= extent_[0] && b[1] <= extent_[1] && b[2] >= extent_[2] &&
      b[3] <= extent_[3]) {
    return;
  }
  double u[6] = {b[0], b[1], b[2], b[3], b[4], b[5]};
  if (step_ > 0) {  // grow, never shrink, while the scene builds up
    u[0] = std::min(u[0], extent_[0]);
    u[1] = std::max(u[1], extent_[1]);
    u[2] = std::min(u[2], extent_[2]);
    u[3] = std::max(u[3], extent_[3]);
  }
  build_grid(u);
}

void ViewDecor::build_grid(const double b[6]) {
  const double span = std::max(b[1] - b[0], b[3] - b[2]);
  if (!std::isfinite(span) || !std::isfinite(b[4])) return;
  step_ = nice_step(span, 10.0);
  extent_[0] = std::floor(b[0] / step_) * step_;
  extent_[1] = std::ceil(b[1] / step_) * step_;
  extent_[2] = std::floor(b[2] / step_) * step_;
  extent_[3] = std::ceil(b[3] / step_) * step_;
  if (extent_[1] <= extent_[0]) extent_[1] = extent_[0] + step_;
  if (extent_[3] <= extent_[2]) extent_[3] = extent_[2] + step_;
  const double z = b[4];
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto line = [&](double x0, double y0, double x1, double y1) {
    const vtkIdType a = points->InsertNextPoint(x0, y0, z);
    const vtkIdType c = points->InsertNextPoint(x1, y1, z);
    const vtkIdType ids[2] = {a, c};
    lines->InsertNextCell(2, ids);
  };
  const auto nx = std::lround((extent_[1] - extent_[0]) / step_);
  const auto ny = std::lround((extent_[3] - extent_[2]) / step_);
  for (long i = 0; i <= nx; ++i) {
    line(extent_[0] + i * step_, extent_[2], extent_[0] + i * step_, extent_[3]);
  }
  for (long j = 0; j <= ny; ++j) {
    line(extent_[0], extent_[2] + j * step_, extent_[1], extent_[2] + j * step_);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  vtkPolyDataMapper::SafeDownCast(grid_->GetMapper())->SetInputData(poly);
  grid_label_->SetInput(QCoreApplication::translate("agrimap::render::VtkView", "grid %1")
                            .arg(QString::fromStdString(format_length(step_)))
                            .toUtf8()
                            .constData());
  set_grid_visible(grid_visible_);
}

void ViewDecor::set_grid_visible(bool on) {
  grid_visible_ = on;
  grid_->SetVisibility(on && step_ > 0);
  grid_label_->SetVisibility(on && step_ > 0);
}

void ViewDecor::set_legend(const std::optional<LegendSpec>& spec) {
  ramp_->VisibilityOff();
  ramp_title_->VisibilityOff();
  classes_->VisibilityOff();
  legend_text_.clear();
  if (!spec) return;
  // Swatches: the classes drawn, or the values of a categorical (or constant) field.
  std::vector<std::pair<std::string, Rgb8>> entries;
  if (spec->mode == ColorMode::kClass) {
    for (std::uint8_t code : spec->classes) {
      const char* name = asprs_class_name(code);
      entries.emplace_back(
          std::to_string(code) + " " +
              (name ? view_tr(name).toStdString()
                    : QCoreApplication::translate("agrimap::render::VtkView", "class")
                          .toStdString()),
          class_colour(code));
    }
  } else if (spec->mode == ColorMode::kField && !spec->values.empty()) {
    const bool constant = spec->range.hi == spec->range.lo && spec->values.size() == 1;
    for (float v : spec->values) {
      entries.emplace_back(
          spec->title + " " + QString::number(v, 'g', 6).toStdString(),
          constant ? ramp_colour(ColorMode::kField, 0.5f) : field_category_colour(v));
    }
  }
  if (!entries.empty() || spec->mode == ColorMode::kClass) {
    const bool more = entries.size() > 12;
    const auto n = static_cast<int>(std::min<std::size_t>(entries.size(), 12)) + (more ? 1 : 0);
    classes_->SetNumberOfEntries(n);
    for (int i = 0; i < n; ++i) {
      const bool last = more && i == n - 1;
      const std::string text =
          last ? QCoreApplication::translate("agrimap::render::VtkView", "... more values")
                     .toStdString()
               : entries[static_cast<std::size_t>(i)].first;
      const Rgb8 c = last ? Rgb8{0, 0, 0} : entries[static_cast<std::size_t>(i)].second;
      double rgb[3] = {c.r / 255.0, c.g / 255.0, c.b / 255.0};
      classes_->SetEntry(i, swatch_, text.c_str(), rgb);
      legend_text_ += text + "\n";
    }
    if (!spec->note.empty()) legend_text_ += spec->note + "\n";
    classes_->SetPosition2(0.27, 0.035 * n + 0.02);
    classes_->SetVisibility(n > 0);
    return;
  }
  if (spec->mode == ColorMode::kSubmap || !(spec->range.hi > spec->range.lo)) return;
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(64);
  lut->SetRange(spec->range.lo, spec->range.hi);
  for (int i = 0; i < 64; ++i) {
    const Rgb8 c = ramp_colour(spec->mode, static_cast<float>(i) / 63.f);
    lut->SetTableValue(i, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
  }
  ramp_->SetLookupTable(lut);
  const std::string title =
      spec->mode == ColorMode::kField ? spec->title : ramp_title(spec->mode).toStdString();
  ramp_title_->SetInput(title.c_str());
  ramp_title_->VisibilityOn();
  ramp_->VisibilityOn();
  legend_text_ = title + " " + QString::number(spec->range.lo, 'g', 4).toStdString() + " .. " +
                 QString::number(spec->range.hi, 'g', 4).toStdString();
  if (!spec->note.empty()) legend_text_ += " (" + spec->note + ")";
}

bool ViewDecor::legend_visible() const {
  return ramp_->GetVisibility() || classes_->GetVisibility();
}

std::string ViewDecor::legend_text() const { return legend_text_; }

}  // namespace agrimap::render
