// A small time plot of the IMU streams ticked in the Dataset dock: the yaw rate [deg/s]
// and the acceleration magnitude [m/s^2] over the recording, with the timeline cursor as a
// vertical line; each stream its own pair of curves. Hidden while no IMU stream is ticked.
#pragma once

#include <QWidget>
#include <map>
#include <vector>

namespace agrimap::workbench {

struct ImuSeries {
  std::vector<double> t;         // [s] stamps
  std::vector<double> yaw_rate;  // [deg/s] angular velocity about z
  std::vector<double> accel;     // [m/s^2] |linear acceleration|
};

class ImuPlot : public QWidget {
  Q_OBJECT

 public:
  explicit ImuPlot(QWidget* parent = nullptr);
  void set_series(const QString& stream, ImuSeries series);  // empty t: removes it
  void set_cursor(double stamp);
  int series_count() const { return static_cast<int>(series_.size()); }
  QSize sizeHint() const override { return {300, 110}; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  std::map<QString, ImuSeries> series_;
  double cursor_ = 0.0;
};

}  // namespace agrimap::workbench
