// Manual loop closure end to end on the Intel lab log through cartographer2d_scan with the
// shipped preset and automatic loop closure off (the drifting run of
// plugins/afpcp_slam/carmen_manual_closure_test.cpp): on the Map tab's loop-closure tool a
// click picks a revisiting scan, a drag puts it where the corrected poses say it belongs
// (off by a few decimetres, as by eye), M matches it with the pipeline's matcher, Enter
// accepts it; the session re-runs the global steps and the graph has the manual closure, the
// Log says so; Ctrl+Z takes it out again. Screenshots go to AGRIMAP_SCREENSHOT_DIR as
// loop-closure-*.png.
#include <QApplication>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <cmath>
#include <map>
#include <memory>

#include "gui_test_util.h"
#include "io/laser_logs/carmen_log.h"
#include "pipeline/project.h"
#include "render/map_view.h"
#include "workbench/log_dock.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/project_controller.h"
#include "workbench_run.h"

namespace agrimap::gui_test {

using workbench::MapEditor;

namespace {

const std::string kLog =
    std::string(AGRIMAP_SHARED_DATA_DIR) + "/laser2d/carmen/intel-corrected.log.gz";

}  // namespace

class LoopClosureTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    if (!QFileInfo::exists(QString::fromStdString(kLog))) QSKIP("no shared data");
    registry_.load_directory(pipeline::default_plugin_dir());
    QVERIFY2(registry_.find_pipeline("cartographer2d_scan"), "the afpcp_slam plugin is missing");
    pipeline::Project p;
    p.inputs = {{kLog, ""}};
    p.pipeline_id = "cartographer2d_scan";
    p.preset = "carmen-keyframes";
    p.parameters = {{"loop_closure", false}};
    const QString project = dir_.filePath("intel.agrimap.json");
    QVERIFY(pipeline::save_project(p, project.toStdString()).ok());
    const std::string failed = open_and_run(window_, registry_, project);
    QVERIFY2(failed.empty(), failed.c_str());
    editor_ = window_->map_editor();
    QTRY_COMPARE(editor_->loop_product(), std::string("loop_closures"));
    editor_->view()->fit();
    editor_->set_tool(MapEditor::Tool::kLoops);
    QApplication::processEvents();
  }

  void cleanupTestCase() { window_.reset(); }

  void a_placed_scan_is_matched_accepted_and_undone() {
    workbench::LoopTool* tool = editor_->loop_tool();
    const PoseGraph2D* g = tool->graph();
    QVERIFY(g && g->links.empty());  // automatic loop closure is off
    // A revisit by the corrected poses: the first node within 1 m of where a submap started at
    // least 200 nodes earlier.
    auto log = io::read_carmen_log(kLog);
    QVERIFY(log.ok());
    const auto truth = [&](double stamp) {
      for (std::size_t k = 0; k < log->reference.size(); ++k) {
        if (std::abs(log->reference[k].stamp - stamp) < 1e-4) return log->reference[k].pose;
      }
      return Pose2{NAN, NAN, NAN};
    };
    int node = -1, submap = -1;
    for (std::size_t j = 0; j < g->nodes.size() && node < 0; ++j) {
      for (std::size_t s = 0; s < g->submaps.size() && node < 0; ++s) {
        const int first = g->find_node(g->submaps[s].stamp);
        if (first < 0 || static_cast<int>(j) - first < 200) continue;
        const Pose2 a = truth(g->submaps[s].stamp), b = truth(g->nodes[j].stamp);
        if (std::hypot(a.x - b.x, a.y - b.y) < 1.0) node = static_cast<int>(j), submap = s;
      }
    }
    QVERIFY2(node >= 0, "no revisit in the log");
    const auto& sm = g->submaps[static_cast<std::size_t>(submap)];
    const Pose2 rel = compose(inverse(truth(sm.stamp)), truth(g->nodes[node].stamp));
    const Pose2 want = compose(sm.pose, compose(rel, Pose2{0.25, -0.15, 0.0}));
    // Click the pose, drag it over the place; the rotation is set as Q / E would.
    render::MapView* view = editor_->view();
    const Pose2 from = g->nodes[static_cast<std::size_t>(node)].pose;
    const auto px = [view](double x, double y) { return view->to_widget(QPointF(x, y)).toPoint(); };
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, px(from.x, from.y));
    QTest::mouseMove(view, px((from.x + want.x) / 2, (from.y + want.y) / 2));
    QTest::mouseMove(view, px(want.x, want.y));
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, px(want.x, want.y));
    QCOMPARE(tool->picked().value_or(-1), node);
    QVERIFY(std::hypot(tool->placed().x - want.x, tool->placed().y - want.y) < 3.0 / view->scale());
    tool->place({tool->placed().x, tool->placed().y, want.yaw});
    QTest::keyClick(view, Qt::Key_Q);  // 1 deg off, for the matcher to take back
    QCOMPARE(tool->target(), submap);
    QTest::keyClick(view, Qt::Key_M);
    QVERIFY(tool->result().has_value());
    QVERIFY2(tool->result()->score > 0.5, qPrintable(QString::number(tool->result()->score)));
    // Zoomed in (x4.5) on the placed scan, for the user guide.
    const QPointF at = view->to_widget(QPointF(want.x, want.y));
    QWheelEvent wheel(at, view->mapToGlobal(at), QPoint(), QPoint(0, 1000), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view, &wheel);
    QApplication::processEvents();
    save_screenshot(window_->screenshot(), "loop-closure-matched.png");
    QTest::keyClick(view, Qt::Key_Return);
    QCOMPARE(editor_->edits().size(), std::size_t{1});
    // The session re-runs the global steps with the closure.
    QTRY_VERIFY_WITH_TIMEOUT(tool->graph() && tool->graph()->links.size() == 1, 300000);
    QCOMPARE(static_cast<int>(tool->graph()->links[0].origin),
             static_cast<int>(PoseGraph2D::Link::Origin::kManual));
    QVERIFY(window_->log_dock()->text().contains("manual loop closure: the node at"));
    window_->worker()->wait_idle();  // the map step after it
    QTest::qWait(200);
    QApplication::processEvents();
    save_screenshot(window_->screenshot(), "loop-closure-accepted.png");
    QVERIFY(!tool->reject(0));  // only automatic closures are rejected
    editor_->undo_stack()->undo();
    QVERIFY(editor_->edits().empty());
    QTRY_VERIFY_WITH_TIMEOUT(tool->graph() && tool->graph()->links.empty(), 300000);
  }

 private:
  QTemporaryDir dir_;
  pipeline::PluginRegistry registry_;
  std::unique_ptr<workbench::MainWindow> window_;
  MapEditor* editor_ = nullptr;
};

}  // namespace agrimap::gui_test

QTEST_MAIN(agrimap::gui_test::LoopClosureTest)
#include "loop_closure_test.moc"
