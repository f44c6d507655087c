#include "workbench/view_panel.h"

#include <QAction>
#include <QCoreApplication>
#include <QLabel>
#include <QToolBar>
#include <QVBoxLayout>

#include "io/cloud/point_fields.h"
#include "render/cloud_colors.h"

namespace agrimap::workbench {
namespace {

QString num(double v, int decimals) { return QString::number(v, 'f', decimals); }

}  // namespace

ViewPanel::ViewPanel(render::VtkView* view, QWidget* parent) : QWidget(parent), view_(view) {
  auto* bar = new QToolBar;
  bar->setObjectName("view_tools");
  bar->addAction(tr("Fit"), view_, &render::VtkView::reset_camera)
      ->setToolTip(tr("Show the whole scene, looking obliquely from the south"));
  bar->addAction(tr("Top"), view_, &render::VtkView::view_top_down)
      ->setToolTip(tr("Look straight down, x to the right and y up"));
  QAction* grid = bar->addAction(tr("Grid"));
  grid->setCheckable(true);
  grid->setChecked(view_->ground_grid_visible());
  grid->setToolTip(tr("A ground grid under the scene; its spacing is written bottom left"));
  connect(grid, &QAction::toggled, view_, &render::VtkView::set_ground_grid_visible);
  measure_ = bar->addAction(tr("Measure"));
  measure_->setCheckable(true);
  measure_->setToolTip(tr("Click two points to measure the distance between them"));
  connect(measure_, &QAction::toggled, this, [this](bool on) {
    first_.reset();
    view_->remove_layer("measure");
    info_->setText(on ? tr("Measure: click the first point") : QString());
  });
  info_ = new QLabel;
  info_->setObjectName("pick_info");
  // A long description must not widen the tab: the view would change size (and its camera
  // the projection) under the user's next click.
  info_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  info_->setMinimumWidth(0);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  info_->setToolTip(tr("Click a point in the view to see its coordinates and attributes"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* top = new QHBoxLayout;
  top->addWidget(bar);
  top->addWidget(info_, 1);
  layout->addLayout(top);
  layout->addWidget(view_, 1);
  connect(view_, &render::VtkView::clicked, this, [this](QPointF px) { on_click(px); });
}

QString ViewPanel::info() const { return info_->text(); }

QString ViewPanel::describe(const render::VtkView::PointPick& pick) {
  const Eigen::Vector3d& p = pick.position;
  QStringList parts{QString::fromStdString(pick.layer) + " #" + QString::number(pick.index + 1),
                    tr("x %1  y %2  z %3 m").arg(num(p.x(), 3), num(p.y(), 3), num(p.z(), 3))};
  const PointCloudFrame* f = pick.frame.get();
  if (f && f->georef.georeferenced()) {
    const auto& g = f->georef;
    const QString crs = g.crs.epsg > 0 ? QString("EPSG:%1").arg(g.crs.epsg) : tr("CRS");
    parts << tr("%1 E %2  N %3  H %4")
                 .arg(crs, num(g.to_crs(0, static_cast<float>(p.x())), 3),
                      num(g.to_crs(1, static_cast<float>(p.y())), 3),
                      num(g.to_crs(2, static_cast<float>(p.z())), 3));
  }
  const PointXYZIRT& q = (*pick.cloud)[pick.index];
  const bool all_fields = f == nullptr;  // a bare cloud: show what the point type holds
  if (all_fields || f->has_field("intensity")) parts << tr("intensity %1").arg(q.intensity);
  if (all_fields || f->has_field("ring")) parts << tr("ring %1").arg(q.ring);
  if (all_fields || f->has_field("time")) parts << tr("time %1 s").arg(num(q.time, 6));
  if (f && f->labels.size() == pick.cloud->size()) {
    const std::uint8_t code = f->labels[pick.index];
    const char* name = render::asprs_class_name(code);
    parts << tr("class %1%2")
                 .arg(code)
                 .arg(name ? " " + QCoreApplication::translate("agrimap::render::VtkView", name)
                           : QString());
  }
  if (f && f->instances.size() == pick.cloud->size()) {
    parts << tr("instance %1").arg(f->instances[pick.index]);
  }
  if (f && f->has_rgb()) {
    const auto& c = f->rgb[pick.index];
    parts << tr("rgb %1 %2 %3").arg(c[0]).arg(c[1]).arg(c[2]);
  }
  // The source's own fields (LAS returns, GPS time, extra bytes ...); a flag only when set.
  if (f && f->cloud && f->cloud->size() == pick.cloud->size()) {
    for (const io::PointField& field : io::point_fields(*f)) {
      if (field.source != io::PointField::Source::kRecord) continue;  // shown above
      const double v = io::point_field_value(*f, field, pick.index);
      const bool flag = field.record.flag();
      if (flag && v == 0.0) continue;
      parts << QString::fromStdString(field.name) + " " +
                   (flag ? QString() : QString::number(v, 'g', field.name == "gps_time" ? 15 : 6));
    }
  }
  return parts.join("   ");
}

void ViewPanel::on_click(QPointF px) {
  const auto pick = view_->pick_point(px);
  if (!measure_->isChecked()) {
    info_->setText(pick ? describe(*pick) : tr("no point under the cursor"));
    if (pick) emit picked(info_->text());
    return;
  }
  if (!pick) {
    info_->setText(tr("Measure: no point under the cursor, click on a point"));
    return;
  }
  if (!first_ || measured_) {  // a new measurement
    first_ = pick->position;
    measured_.reset();
    view_->remove_layer("measure");
    info_->setText(tr("Measure: click the second point"));
    return;
  }
  const Eigen::Vector3d d = pick->position - *first_;
  measured_ = d.norm();
  view_->set_polyline_layer("measure", {*first_, pick->position}, QColor(255, 220, 0), 3.f);
  info_->setText(tr("distance %1 m   horizontal %2 m   height difference %3 m")
                     .arg(num(*measured_, 3), num(d.head<2>().norm(), 3), num(d.z(), 3)));
  emit picked(info_->text());
}

}  // namespace agrimap::workbench
