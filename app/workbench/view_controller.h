// Draws what the session's frames mean in the 3D view and keeps the viewing docks in step:
// the accumulated map cloud ("map_cloud"), the frame at the timeline cursor ("input" before
// it ran, "frame" at its matched pose after: the ghost over the map), the ROI box ("roi",
// with draggable faces bound to the pipeline's ROI parameter), the Inspector's submaps
// ("submap") and the kept A/B runs ("ab_map", "ab_trajectory"). Product layers (trajectory,
// clouds by product name) stay with ProductLayers.
#pragma once

#include <QColor>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>

#include "io/dataset.h"
#include "pipeline/registry.h"
#include "workbench/frame_history.h"
#include "workbench/inspector_dock.h"
#include "workbench/run_compare.h"
#include "workbench/session_snapshot.h"

namespace agrimap::render {
class VtkView;
}

namespace agrimap::workbench {

class LayersDock;
class PipelineDock;
class SessionWorker;
class Timeline;

class ViewController : public QObject {
  Q_OBJECT

 public:
  struct Parts {
    render::VtkView& view;
    SessionWorker& worker;
    const pipeline::PluginRegistry& registry;
    PipelineDock& pipeline;
    Timeline& timeline;
    InspectorDock& inspector;
    LayersDock& layers;
  };
  explicit ViewController(Parts parts, QObject* parent = nullptr);

  // The opened recording (nullptr: none); its `ground_truth.tum` neighbour, when present,
  // becomes the Inspector's reference trajectory.
  void set_dataset(std::shared_ptr<io::Dataset> dataset);
  const FrameHistory& history() const { return history_; }
  // Shows the ROI as a box with draggable faces (false: as a wireframe only).
  void set_roi_editing(bool on);
  bool roi_editing() const { return roi_editing_; }
  const KeptRun* kept(bool b) const;
  std::optional<std::string> roi_key() const;  // the pipeline's ROI parameter, if any
  // Most points of the accumulated map cloud (each frame thinned evenly beyond it).
  static constexpr std::size_t kMapPoints = 2000000;

 signals:
  void refreshed();  // the map layers were rebuilt (tests)
  // The scan at the cursor in the map frame, drawn over the map in `colour` (null: none).
  void ghost_changed(std::shared_ptr<const agrimap::Cloud> cloud, QColor colour);

 private:
  void on_opened(const QString& error);
  void on_frame(const FrameRecord& r);
  void on_stopped(const SessionSnapshot& s);
  void on_cursor(double stamp, int frame);
  void on_roi_edited(const Roi& roi);
  void refresh();  // map cloud, cursor frame, submaps, ROI box
  void show_cursor_frame();
  void show_raw_frame(int frame);
  void show_roi();
  void show_submap();
  void show_ab();
  void keep(bool as_b);
  void load_reference(const QString& path);
  void update_figures();
  std::vector<double> frame_stamps() const;

  Parts p_;
  std::shared_ptr<io::Dataset> dataset_;
  std::shared_ptr<const pipeline::PipelineDef> def_;
  FrameHistory history_;
  std::shared_ptr<const Trajectory> optimised_;  // the run's trajectory product
  std::shared_ptr<const Cloud> map_;             // the live map cloud
  std::optional<KeptRun> a_, b_;
  std::shared_ptr<const Trajectory> reference_;
  QString reference_error_;
  QElapsedTimer since_refresh_;
  QTimer refresh_later_;
  bool roi_editing_ = false;
  int raw_frame_ = -1;                     // frame of the dataset shown as "input"
  std::shared_ptr<const Cloud> raw_scan_;  // its points when it is a LaserScan
};

}  // namespace agrimap::workbench
