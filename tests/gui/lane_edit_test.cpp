// The lane-graph editor end to end on agrisim's 0.1 ha berry scene run through uav_lanes: the
// Map tab draws the graph and the lanes; a node of the first lane dragged with Shift stays
// where it was dropped, without Shift it snaps back to the lane centre; an edge of the first
// lane clicked with the block tool re-routes that lane around it (longer, off the edge), with
// the re-planning timed. Screenshots go to AGRIMAP_SCREENSHOT_DIR as lane-edit-*.png.
#include <QApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <memory>

#include <cmath>

#include "edit/lane_plan.h"
#include "eval/path_metrics.h"
#include "gui_test_util.h"
#include "pipeline/project.h"
#include "render/map_view.h"
#include "render/vtk_view.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/project_controller.h"
#include "workbench_run.h"

namespace agrimap::gui_test {

using V = Eigen::Vector2d;
using workbench::LaneMode;
using workbench::MapEditor;

namespace {

double length(const std::vector<V>& poly) {
  double l = 0;
  for (std::size_t i = 1; i < poly.size(); ++i) l += (poly[i] - poly[i - 1]).norm();
  return l;
}

}  // namespace

class LaneEditTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QProcess sim;
    sim.start(AGRIMAP_CLI_BINARY,
              {"simulate", "uav", "--set", "area_ha=0.1", "-q", "--out", dir_.filePath("berry")});
    QVERIFY(sim.waitForFinished(600000));
    QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
    registry_.load_directory(pipeline::default_plugin_dir());
    QVERIFY2(registry_.find_pipeline("uav_lanes"), "the uav_lanes plugin is missing");
    pipeline::Project p;
    p.inputs = {{dir_.filePath("berry/uav.las").toStdString(), ""}};
    p.pipeline_id = "uav_lanes";
    const QString project = dir_.filePath("lanes.agrimap.json");
    QVERIFY(pipeline::save_project(p, project.toStdString()).ok());
    const std::string failed = open_and_run(window_, registry_, project);
    QVERIFY2(failed.empty(), failed.c_str());
    editor_ = window_->map_editor();
    QTRY_COMPARE(editor_->lane_product(), std::string("lane_graph"));
    QTRY_VERIFY(editor_->lane_scene().lanes.size() >= 3);
    editor_->view()->fit();
    editor_->set_tool(MapEditor::Tool::kLanes);
    QApplication::processEvents();
    save_screenshot(window_->screenshot(), "lane-edit-graph.png");
  }

  void cleanupTestCase() { window_.reset(); }

  void a_moved_node_snaps_unless_shift() {
    render::MapView* view = editor_->view();
    editor_->set_lane_mode(LaneMode::kMove);
    const auto& scene = editor_->lane_scene();
    const std::vector<V> lane = scene.lanes[0];
    // The graph node nearest the middle of the first lane, and across the lane from it.
    const V middle = lane[lane.size() / 2];
    V node = scene.graph.nodes().front().position;
    for (const auto& n : scene.graph.nodes()) {
      if ((n.position - middle).norm() < (node - middle).norm()) node = n.position;
    }
    const V across = (lane.back() - lane.front()).normalized();
    const V off = node + 0.35 * V(-across.y(), across.x());
    const auto px = [view](const V& p) { return view->to_widget(QPointF(p.x(), p.y())).toPoint(); };
    const auto drag = [&](const V& from, const V& to, Qt::KeyboardModifiers mods) {
      QTest::mousePress(view, Qt::LeftButton, mods, px(from));
      QTest::mouseMove(view, px(0.5 * (from + to)));
      QTest::mouseMove(view, px(to));
      QTest::mouseRelease(view, Qt::LeftButton, mods, px(to));
    };
    const std::size_t before = editor_->edits().size();
    drag(node, off, Qt::ShiftModifier);
    QCOMPARE(editor_->edits().size(), before + 1);
    const auto& moved =
        std::get<edit::LaneMoveNode>(std::get<edit::LaneEdit>(editor_->edits().back().op).op);
    QVERIFY((moved.at - node).norm() < 1e-9);
    QVERIFY2((moved.to - off).norm() < 2.0 / view->scale(), "Shift: dropped where released");
    bool there = false;
    for (const auto& n : editor_->lane_scene().graph.nodes()) there |= n.position == moved.to;
    QVERIFY(there);
    save_screenshot(window_->screenshot(), "lane-edit-moved.png");
    editor_->undo_stack()->undo();
    QCOMPARE(editor_->edits().size(), before);
    // Without Shift it snaps to the ridge of the structure map: dropped 1.2 m along the lane
    // and 0.35 m off it, it lands on the lane centre (the run's lane runs along the ridge).
    const V off_along = off + 1.2 * across;
    drag(node, off_along, Qt::NoModifier);
    QCOMPARE(editor_->edits().size(), before + 1);
    const auto& snapped =
        std::get<edit::LaneMoveNode>(std::get<edit::LaneEdit>(editor_->edits().back().op).op);
    const double from_ridge = eval::distance_to_polyline(snapped.to, lane);
    const double dropped = eval::distance_to_polyline(off_along, lane);
    qInfo("dropped %.3f m from the lane, snapped to %.3f m from it", dropped, from_ridge);
    QVERIFY2(dropped > 0.25, qPrintable(QString::number(dropped)));
    QVERIFY2(from_ridge < 0.15, qPrintable(QString::number(from_ridge)));
    QVERIFY((snapped.to - off_along).norm() <= 0.5 + 1e-9);  // within the snap radius
  }

  void a_blocked_edge_reroutes_the_lane() {
    render::MapView* view = editor_->view();
    editor_->set_lane_mode(LaneMode::kBlockEdge);
    const std::vector<V> lane = editor_->lane_scene().lanes[0];
    const std::size_t k = lane.size() / 3;
    const V a = lane[k], b = lane[k + 1], mid = 0.5 * (a + b);
    const auto at = view->to_widget(QPointF(mid.x(), mid.y())).toPoint();
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at);
    const double click_ms = t.nsecsElapsed() / 1e6;
    const auto& blocked =
        std::get<edit::LaneBlockEdge>(std::get<edit::LaneEdit>(editor_->edits().back().op).op);
    QVERIFY(blocked.blocked);
    const std::vector<V> rerouted = editor_->lane_scene().lanes[0];
    for (std::size_t i = 0; i + 1 < rerouted.size(); ++i) {
      const bool uses =
          (rerouted[i] == a && rerouted[i + 1] == b) || (rerouted[i] == b && rerouted[i + 1] == a);
      QVERIFY2(!uses, "the re-planned lane still uses the blocked edge");
    }
    qInfo("lane 1: %.2f m -> %.2f m", length(lane), length(rerouted));
    QVERIFY(length(rerouted) > length(lane) + 2.0);
    QVERIFY(editor_->lane_scene().graph.node_count() > 100);
    qInfo("graph of %zu nodes, %zu edges: block click to redrawn lanes %.1f ms",
          editor_->lane_scene().graph.node_count(), editor_->lane_scene().graph.edge_count(),
          click_ms);
    QVERIFY2(click_ms < 100.0, qPrintable(QString::number(click_ms)));
    QApplication::processEvents();
    save_screenshot(window_->screenshot(), "lane-edit-blocked.png");
    // Zoomed in (x4.5) on the blocked edge: the view alone, for the user guide.
    QWheelEvent wheel(QPointF(at), view->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 1000),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view, &wheel);
    QApplication::processEvents();
    save_screenshot(view->grab().toImage(), "lane-edit-blocked-zoom.png");
    // Undo brings the lane back through the edge.
    editor_->undo_stack()->undo();
    QCOMPARE(editor_->lane_scene().lanes[0], lane);
  }

 private:
  pipeline::PluginRegistry registry_;
  QTemporaryDir dir_;
  std::unique_ptr<workbench::MainWindow> window_;
  MapEditor* editor_ = nullptr;
};

}  // namespace agrimap::gui_test

int main(int argc, char** argv) {
  agrimap::render::set_default_surface_format();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("agrimap-gui-test");
  agrimap::gui_test::LaneEditTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "lane_edit_test.moc"
