// The 3D tab: the view with a tool bar of reading aids (fit, top-down, ground grid,
// measure) and a line that describes the point last clicked: its coordinates in the
// cloud's frame and, for a georeferenced cloud, in its CRS, and every attribute it has.
#pragma once

#include <QWidget>
#include <optional>

#include "render/vtk_view.h"

class QAction;
class QLabel;

namespace agrimap::workbench {

class ViewPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ViewPanel(render::VtkView* view, QWidget* parent = nullptr);
  render::VtkView* view() const { return view_; }
  // What the info line says (tests).
  QString info() const;
  QAction* measure_action() const { return measure_; }
  // The last measured distance [m], when two points were picked in measure mode.
  std::optional<double> measured() const { return measured_; }

  // The description of a picked point, one line (exposed for tests).
  static QString describe(const render::VtkView::PointPick& pick);

 signals:
  void picked(const QString& description);

 private:
  void on_click(QPointF px);
  render::VtkView* view_;
  QLabel* info_;
  QAction* measure_;
  std::optional<Eigen::Vector3d> first_;  // measure mode: the first point [m]
  std::optional<double> measured_;
};

}  // namespace agrimap::workbench
