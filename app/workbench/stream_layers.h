// The streams the user ticks in the Dataset dock, shown before (and while) any pipeline runs,
// as RViz shows topics: a cloud or a laser scan at the timeline cursor (layer "stream
// <name>"); the whole path of an Odometry stream, or of base_link in a TF stream's fixed
// frame ("path <name>"); an Imu stream as a time plot (imu_series()). Several at once; each
// is drawn in its own frame, which the view takes as its world frame.
#pragma once

#include <QObject>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "io/dataset.h"
#include "model/cloud.h"
#include "pipeline/product.h"
#include "workbench/imu_plot.h"

namespace agrimap::render {
class VtkView;
}

namespace agrimap::workbench {

// A cloud product as it is, a LaserScan as its points at z = 0 in the scan's frame (valid
// ranges only); null for other products. `planar` says it came from a scan.
std::shared_ptr<const PointCloudFrame> viewable_frame(const pipeline::Product& product,
                                                      bool* planar = nullptr);

class StreamLayers : public QObject {
  Q_OBJECT

 public:
  explicit StreamLayers(render::VtkView& view, QObject* parent = nullptr);
  void set_dataset(std::shared_ptr<io::Dataset> dataset);  // drops every shown stream
  // Shows or hides stream `name`; an error (unreadable, wrong type) is returned as text.
  QString set_shown(const std::string& name, bool shown);
  bool shown(const std::string& name) const { return shown_.count(name) != 0; }
  void set_cursor(double stamp);  // [s] the clouds and scans follow the timeline
  // [s] stamp of the message of cloud or scan stream `name` now drawn (tests).
  std::optional<double> drawn_stamp(const std::string& name) const;

 signals:
  // An Imu stream was ticked (its series) or unticked (empty series): for the time plot.
  void imu_series(const QString& stream, const agrimap::workbench::ImuSeries& series);

 private:
  void draw(const io::StreamInfo& s);
  QString show_imu(const io::StreamInfo& s, bool on);
  QString draw_tf_path(const io::StreamInfo& s);  // base_link in map/odom/world
  std::optional<io::StreamInfo> info(const std::string& name) const;
  render::VtkView& view_;
  std::shared_ptr<io::Dataset> dataset_;
  std::set<std::string> shown_;      // drawn in the 3D view
  std::set<std::string> imu_shown_;  // plotted
  std::map<std::string, double> drawn_stamp_;
  double cursor_ = 0.0;
};

}  // namespace agrimap::workbench
