// The viewing half of the workbench end to end on a simulated greenhouse: the simulator (a
// pipeline without inputs) runs in the GUI and its recording is written; the recording is
// opened, scrubbed on the timeline, run to the cursor and to the end with AF-PCP; the map
// cloud, trajectory and ROI layers and their colour modes; the Inspector's submaps, the
// ghost of the scan at the cursor, and the A/B comparison against Cartographer 2D with the
// pose errors against the simulator's ground truth; dragging a face of the ROI box; the UAV
// survey (LAS with 16-bit colours) in its recorded colours.
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>

#include "gui_test_classes.h"
#include "gui_test_util.h"
#include "model/cloud.h"
#include "pipeline/exportable.h"
#include "render/map_view.h"
#include "render/vtk_view.h"
#include "workbench/dataset_dock.h"
#include "workbench/inspector_dock.h"
#include "workbench/layers_dock.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/pipeline_dock.h"
#include "workbench/session_worker.h"
#include "workbench/timeline.h"
#include "workbench/view_controller.h"

namespace agrimap::gui_test {

using workbench::MainWindow;
using workbench::SessionResult;
using workbench::SessionSnapshot;

class ViewingTest : public QObject {
  Q_OBJECT

  // Starts `command` and waits for the worker's `stopped` that ends it.
  template <class Fn>
  SessionResult wait_stopped(Fn command, SessionSnapshot* snapshot = nullptr,
                             int timeout_ms = 300000) {
    QSignalSpy stopped(window_->worker(), &workbench::SessionWorker::stopped);
    command();
    QElapsedTimer clock;
    clock.start();
    while ((stopped.isEmpty() || window_->worker()->busy()) && clock.elapsed() < timeout_ms) {
      QTest::qWait(20);
    }
    if (stopped.isEmpty()) return {pipeline::RunState::kFailed, "timed out"};
    if (snapshot) *snapshot = stopped.last().at(0).value<SessionSnapshot>();
    return stopped.last().at(1).value<SessionResult>();
  }

  bool select_and_wait(const std::string& id) {
    if (window_->pipeline_dock()->pipeline_id() == id) {  // preselected when the file opened
      while (window_->worker()->busy()) QTest::qWait(20);
      return window_->pipeline_dock()->session_ready();
    }
    QSignalSpy opened(window_->worker(), &workbench::SessionWorker::opened);
    if (!window_->pipeline_dock()->select_pipeline(id)) return false;
    if (opened.isEmpty() && !opened.wait(60000)) return false;
    while (window_->worker()->busy()) QTest::qWait(20);
    return window_->pipeline_dock()->session_ready();
  }

  // The RGB entry of the Layers dock's colour-mode box, or nullptr.
  QStandardItem* rgb_entry() {
    auto* colour = window_->layers_dock()->findChild<QComboBox*>();
    if (!colour) return nullptr;
    auto* model = qobject_cast<QStandardItemModel*>(colour->model());
    const int row = colour->findData(static_cast<int>(render::ColorMode::kRgb));
    return model && row >= 0 ? model->item(row) : nullptr;
  }

  QImage shot(const QString& name) {
    wait_full_frame(*window_->view());
    const QImage image = window_->screenshot();
    save_screenshot(image, name);
    return image;
  }

 private slots:
  void initTestCase() {
    // Only las_without_colour_offers_no_rgb reads the shared data: the rest simulate theirs.
    registry_.load_directory(AGRIMAP_PLUGIN_DIR);
    if (!registry_.find_pipeline("agrisim_greenhouse") || !registry_.find_pipeline("afpcp")) {
      QFAIL("the agrisim and afpcp_slam plugins were not found in " AGRIMAP_PLUGIN_DIR);
    }
    window_ = std::make_unique<MainWindow>(registry_);
    window_->set_error_dialogs(false);
    window_->resize(1600, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(dir_.isValid());
  }
  void cleanupTestCase() { window_.reset(); }

  void simulator_runs_without_an_input_file() {
    QVERIFY(select_and_wait("agrisim_greenhouse"));
    // 8 s of driving, half the azimuth resolution: 80 sweeps, a few seconds to simulate.
    QVERIFY(window_->pipeline_dock()
                ->apply_overrides({"duration=8", "azimuth_steps=900", "compression=none"})
                .empty());
    SessionSnapshot s;
    const auto r = wait_stopped([this] { window_->pipeline_dock()->run(); }, &s);
    QCOMPARE(pipeline::state_name(r.state), pipeline::state_name(pipeline::RunState::kDone));
    QCOMPARE(s.frames_total, std::size_t{1});  // one empty frame drives the batch step
    auto recording = s.products.at("recording").shared<pipeline::ExportablePtr>();
    QVERIFY(recording && *recording);
    pipeline::Context ctx;
    auto files = (*recording)->write(dir_.path().toStdString(), ctx);
    QVERIFY2(files.ok(), files.ok() ? "" : files.error().c_str());
    QVERIFY(QFileInfo::exists(dir_.filePath("greenhouse.bag")));
    QVERIFY(QFileInfo::exists(dir_.filePath("ground_truth.tum")));
    shot("view-simulator.png");
  }

  void timeline_shows_the_frame_at_the_cursor() {
    QVERIFY(window_->open_file(dir_.filePath("greenhouse.bag")).ok());
    QVERIFY(select_and_wait("afpcp"));
    // 8 nodes pass the motion filter on this short drive: 4 scans per submap make several.
    QVERIFY(window_->pipeline_dock()->apply_overrides({"scans_per_submap=4"}).empty());
    while (window_->worker()->busy()) QTest::qWait(20);
    workbench::Timeline& timeline = *window_->dataset_dock()->timeline();
    QVERIFY(timeline.has_span());
    QCOMPARE(timeline.frame(), 0);
    // The reference next to the bag was picked up for the A/B figures.
    QCOMPARE(window_->inspector_dock()->reference_path(), dir_.filePath("ground_truth.tum"));
    auto opened = io::open_dataset(dir_.filePath("greenhouse.bag").toStdString());
    QVERIFY(opened.ok());
    auto& dataset = **opened;
    std::string stream;
    for (const auto& st : dataset.streams()) {
      if (st.type == "PointCloud2") stream = st.name;
    }
    timeline.set_cursor(dataset.stamp(stream, 40) + 0.01);
    QCOMPARE(timeline.frame(), 40);
    pipeline::Context ctx;
    auto frame40 = dataset.read(stream, 40, ctx);
    QVERIFY(frame40.ok());
    const auto* cloud = frame40->get<PointCloudFrame>();
    QVERIFY(cloud && cloud->cloud);
    render::VtkView& view = *window_->view();
    view.set_layer_visible("input", true);
    QVERIFY(wait_full_frame(view));
    QCOMPARE(view.total_points(), cloud->cloud->size());  // "input" is the only layer shown
    shot("view-timeline.png");
    cursor_ = timeline.cursor();
  }

  void run_to_cursor_stops_at_the_cursor_frame() {
    auto* button = window_->pipeline_dock()->findChild<QPushButton*>("run_to_cursor");
    QVERIFY(button && button->isEnabled());
    SessionSnapshot s;
    const auto r = wait_stopped([button] { button->click(); }, &s);
    QCOMPARE(pipeline::state_name(r.state), pipeline::state_name(pipeline::RunState::kIdle));
    QCOMPARE(s.frames_done, std::size_t{41});  // frames 0..40 are stamped at or before it
    QCOMPARE(window_->viewing()->history().size(), std::size_t{41});
    QVERIFY(window_->view()->has_layer("map_cloud"));
    QVERIFY(window_->view()->has_layer("frame"));
  }

  void run_shows_map_trajectory_and_colour_modes() {
    SessionSnapshot s;
    const auto r = wait_stopped([this] { window_->pipeline_dock()->run(); }, &s);
    QCOMPARE(pipeline::state_name(r.state), pipeline::state_name(pipeline::RunState::kDone));
    render::VtkView& view = *window_->view();
    for (const char* id : {"map_cloud", "trajectory", "frame"}) {
      QVERIFY2(view.has_layer(id), id);
    }
    view.set_layer_visible("input", false);
    view.set_layer_visible("frame", false);
    view.reset_camera();
    // The map holds every frame's deskewed sweep: 80 frames' worth, thinned under the cap.
    const auto* history = &window_->viewing()->history();
    QCOMPARE(history->size(), std::size_t{80});
    const QImage height = shot("view-map-height.png").copy(view.geometry());
    view.set_layer_color_mode("map_cloud", render::ColorMode::kScanTime);
    const QImage time = shot("view-map-scan-time.png").copy(view.geometry());
    view.set_layer_color_mode("map_cloud", render::ColorMode::kSubmap);
    const QImage submap = shot("view-map-submap.png").copy(view.geometry());
    QVERIFY(height != time && time != submap);
    view.set_layer_color_mode("map_cloud", render::ColorMode::kHeight);
    view.set_layer_visible("frame", true);
  }

  void inspector_shows_submaps_and_the_ghost() {
    workbench::InspectorDock& inspector = *window_->inspector_dock();
    const auto submaps = window_->viewing()->history().submaps();
    QVERIFY2(submaps.size() >= 2, "a greenhouse run of 80 sweeps fills more than one submap");
    QCOMPARE(inspector.submap_list()->count(), static_cast<int>(submaps.size()));
    render::VtkView& view = *window_->view();
    inspector.select_submap(1);
    QVERIFY(view.has_layer("submap"));
    inspector.findChild<QCheckBox*>()->setChecked(true);  // "Only this submap"
    QVERIFY(!view.layer_visible("map_cloud"));
    shot("view-submap.png");
    inspector.findChild<QCheckBox*>()->setChecked(false);
    QVERIFY(view.layer_visible("map_cloud"));
    // The ghost is the scan at the cursor: move the cursor to frame 20.
    workbench::Timeline& timeline = *window_->dataset_dock()->timeline();
    timeline.set_cursor(cursor_ - 2.0);  // 20 frames at 10 Hz before frame 40
    const auto* ghost = window_->viewing()->history().at_or_before(timeline.cursor());
    QVERIFY(ghost);
    QCOMPARE(static_cast<int>(ghost->index), timeline.frame());
    QVERIFY(view.has_layer("frame"));
    shot("view-ghosting.png");
    // Item 10: the same scan is drawn on the Map tab, one dot per point of the 3D ghost.
    render::MapView* map = window_->map_editor()->view();
    QVERIFY(map->overlay_point_count() > 100);
    QVERIFY(view.drawn_points() >= map->overlay_point_count());
    window_->views()->setCurrentIndex(1);
    QTest::qWait(100);
    shot("map-ghosting.png");
    window_->views()->setCurrentIndex(0);
    auto* ghosting = inspector.findChild<QCheckBox*>("ghosting");
    QVERIFY(ghosting && ghosting->isChecked());
    ghosting->setChecked(false);  // ghosting off: gone from both views
    QVERIFY(!view.has_layer("frame") && map->overlay_point_count() == 0);
    ghosting->setChecked(true);
    QVERIFY(view.has_layer("frame") && map->overlay_point_count() > 100);
  }

  void ab_compares_afpcp_with_its_control_group() {
    workbench::InspectorDock& inspector = *window_->inspector_dock();
    inspector.findChildren<QPushButton*>().at(0)->click();  // Keep as A
    QVERIFY(window_->viewing()->kept(false));
    QVERIFY(select_and_wait("cartographer2d"));
    QVERIFY(window_->pipeline_dock()->apply_overrides({"scans_per_submap=4"}).empty());
    while (window_->worker()->busy()) QTest::qWait(20);
    const auto r = wait_stopped([this] { window_->pipeline_dock()->run(); });
    QCOMPARE(pipeline::state_name(r.state), pipeline::state_name(pipeline::RunState::kDone));
    inspector.findChildren<QPushButton*>().at(1)->click();  // Keep as B
    const auto* a = window_->viewing()->kept(false);
    const auto* b = window_->viewing()->kept(true);
    QVERIFY(a && b && a->trajectory && b->trajectory);
    QCOMPARE(QString::fromStdString(a->pipeline_id), QString("afpcp"));
    QCOMPARE(QString::fromStdString(b->pipeline_id), QString("cartographer2d"));
    // The figures are core/eval's APE against the simulator's truth (SE(3)-aligned): what
    // `agrimap-cli eval traj --align se3` prints for the same files.
    auto truth = read_tum(dir_.filePath("ground_truth.tum").toStdString());
    QVERIFY(truth.ok());
    const auto fa = workbench::compute_figures(*a, &*truth);
    const auto fb = workbench::compute_figures(*b, &*truth);
    QVERIFY(fa.ape_rmse && fb.ape_rmse);
    qInfo("APE RMSE afpcp %.4f m, cartographer2d %.4f m", *fa.ape_rmse, *fb.ape_rmse);
    QVERIFY(*fa.ape_rmse < 0.02 && *fb.ape_rmse < 0.05);  // both track the 1.6 m drive
    QCOMPARE(a->frames, std::size_t{80});
    QCOMPARE(b->frames, std::size_t{80});
    QVERIFY(*fa.ape_rmse != *fb.ape_rmse);
    QTableWidget* table = inspector.figures_table();
    QCOMPARE(table->item(4, 0)->text(), QString::number(*fa.ape_rmse, 'f', 3));
    QCOMPARE(table->item(4, 1)->text(), QString::number(*fb.ape_rmse, 'f', 3));
    QCOMPARE(table->item(0, 0)->text(), QString::fromStdString(a->label));
    inspector.set_shown(workbench::InspectorDock::Shown::kA);
    render::VtkView& view = *window_->view();
    QVERIFY(view.has_layer("ab_trajectory") && view.layer_visible("ab_map"));
    QVERIFY(!view.layer_visible("map_cloud"));
    shot("view-ab-a.png");
    inspector.set_shown(workbench::InspectorDock::Shown::kB);
    shot("view-ab-b.png");
    inspector.set_shown(workbench::InspectorDock::Shown::kLive);
    QVERIFY(!view.has_layer("ab_map") && view.layer_visible("map_cloud"));
  }

  void dragging_a_roi_face_changes_the_parameter_and_reruns() {
    // afpcp bounds its ROI with height and range limits, not a box: the box is the ROI
    // parameter of cloud_preprocess, here on the bundled demo cloud.
    QVERIFY(window_->open_file(AGRIMAP_DEMO_CLOUD).ok());
    QVERIFY(select_and_wait("cloud_preprocess"));
    QCOMPARE(pipeline::state_name(wait_stopped([this] { window_->pipeline_dock()->run(); }).state),
             pipeline::state_name(pipeline::RunState::kDone));
    render::VtkView& view = *window_->view();
    QVERIFY(!view.has_layer("roi"));  // the crop is off by default: no stray box
    workbench::PipelineDock& dock = *window_->pipeline_dock();
    const auto key = window_->viewing()->roi_key();
    QVERIFY(key);
    // A box inside the demo cloud, so that every face can be seen and grabbed.
    QVERIFY(dock.apply_overrides({"crop_enabled=true", "roi=1,-1,0.05,3,1,1.2,0.2,15"}).empty());
    while (window_->worker()->busy()) QTest::qWait(20);
    QVERIFY(view.has_layer("roi"));
    const Roi before = std::get<Roi>(dock.values().at(*key));
    window_->layers_dock()->roi_editing_box()->setChecked(true);
    QVERIFY(view.roi_widget_visible());
    view.set_layer_visible("input", true);  // the whole cloud: the box sits well inside it
    view.reset_camera();
    QVERIFY(wait_full_frame(view));
    const auto face = view.roi_face_on_screen(1);  // +x
    const auto centre_lo = view.roi_face_on_screen(0);
    QVERIFY(face && centre_lo);
    qInfo("ROI box: -x face at (%.0f, %.0f) px, +x face at (%.0f, %.0f) px", centre_lo->x(),
          centre_lo->y(), face->x(), face->y());
    QVERIFY(view.rect().contains(face->toPoint()) && view.rect().contains(centre_lo->toPoint()));
    shot("view-roi-box.png");
    // Drag the +x face a quarter of the way towards the -x face.
    const QPoint from = face->toPoint();
    const QPoint to = (*face + (*centre_lo - *face) * 0.25).toPoint();
    QSignalSpy edited(&view, &render::VtkView::roi_edited);
    QSignalSpy stopped(window_->worker(), &workbench::SessionWorker::stopped);
    QSignalSpy checked(window_->worker(), &workbench::SessionWorker::param_checked);
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= 10; ++i) {
      QTest::mouseMove(&view, from + (to - from) * i / 10);
      QTest::qWait(10);
    }
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, to);
    QVERIFY2(edited.count() == 1, "no ROI edit came from the drag");
    const Roi moved = edited.first().at(0).value<Roi>();
    QVERIFY(moved.max_x < before.max_x);
    QCOMPARE(moved.min_x, before.min_x);
    QCOMPARE(moved.min_y, before.min_y);
    QCOMPARE(moved.max_z, before.max_z);
    // The panel shows the new value and the session re-runs with it (a rejected value would
    // not: say why instead of waiting for a run that never comes).
    QVERIFY(!checked.isEmpty() || checked.wait(60000));
    const auto result = checked.last().at(0).value<workbench::ParamResult>();
    QVERIFY2(result.issues.empty(),
             result.issues.empty() ? "" : (result.key + ": " + result.issues[0].message).c_str());
    qInfo("dragged ROI max_x %.3f -> %.3f m", before.max_x, moved.max_x);
    QVERIFY(!stopped.isEmpty() || stopped.wait(120000));
    while (window_->worker()->busy()) QTest::qWait(20);
    QCOMPARE(std::get<Roi>(dock.values().at(*key)).max_x, moved.max_x);
    shot("view-roi-edited.png");
    window_->layers_dock()->roi_editing_box()->setChecked(false);
    QVERIFY(!view.roi_widget_visible());
  }

  void uav_survey_is_shown_in_its_recorded_colours() {
    // The agrisim UAV survey: LAS 1.4 point format 7 with 16-bit colours, as the README's
    // screenshot makes it (0.1 ha, about a million points).
    QVERIFY(select_and_wait("agrisim_uav"));
    QVERIFY(window_->pipeline_dock()->apply_overrides({"area_ha=0.1"}).empty());
    SessionSnapshot s;
    const auto r = wait_stopped([this] { window_->pipeline_dock()->run(); }, &s);
    QCOMPARE(pipeline::state_name(r.state), pipeline::state_name(pipeline::RunState::kDone));
    auto survey = s.products.at("survey").shared<pipeline::ExportablePtr>();
    QVERIFY(survey && *survey);
    pipeline::Context ctx;
    auto files = (*survey)->write(dir_.path().toStdString(), ctx);
    QVERIFY2(files.ok(), files.ok() ? "" : files.error().c_str());
    QVERIFY(window_->open_file(dir_.filePath("uav.las")).ok());
    while (window_->worker()->busy()) QTest::qWait(20);
    render::VtkView& view = *window_->view();
    QVERIFY(view.layer_has_rgb("input"));
    QVERIFY(view.layer_color_mode("input") == render::ColorMode::kRgb);
    // The Layers dock offers RGB for this cloud.
    auto* colour = window_->layers_dock()->findChild<QComboBox*>();
    QVERIFY(colour && rgb_entry());
    QVERIFY(rgb_entry()->isEnabled());
    QCOMPARE(colour->currentIndex(), rgb_entry()->row());
    view.reset_camera();
    const QImage rgb = shot("view-rgb.png").copy(view.geometry());
    view.set_layer_color_mode("input", render::ColorMode::kHeight);
    const QImage height = shot("view-rgb-as-height.png").copy(view.geometry());
    // The simulator's soil, grass, crop and hedge colours are dim earth tones and greens:
    // red and green above blue, no channel above 160. The height map has no such colour (its
    // greens with little blue are bright), nor has the background.
    auto natural = [](const QImage& im) {
      std::size_t n = 0, all = 0;
      for (int y = 0; y < im.height(); y += 2) {
        for (int x = 0; x < im.width(); x += 2, ++all) {
          const QColor c = im.pixelColor(x, y);
          n += c.red() > c.blue() + 8 && c.green() > c.blue() + 8 &&
               std::max({c.red(), c.green(), c.blue()}) < 160;
        }
      }
      return static_cast<double>(n) / static_cast<double>(all);
    };
    qInfo("pixels in natural colours: RGB %.1f %%, height %.1f %%", 100 * natural(rgb),
          100 * natural(height));
    QVERIFY(natural(rgb) > 0.04);  // 8.9 % here: the points leave background between them
    QVERIFY(natural(height) < 0.01);
    view.set_layer_color_mode("input", render::ColorMode::kRgb);
    QVERIFY(view.layer_color_mode("input") == render::ColorMode::kRgb);
  }

  void las_without_colour_offers_no_rgb() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    // A LAS file without colour (point format 1), opened after the coloured survey: RGB is
    // not offered and cannot be set.
    QVERIFY(window_->open_file(shared_data_path("aerial/mvk-thin.las")).ok());
    render::VtkView& view = *window_->view();
    QVERIFY(!view.layer_has_rgb("input"));
    QVERIFY(rgb_entry() && !rgb_entry()->isEnabled());
    const auto before = view.layer_color_mode("input");
    QVERIFY(before && *before != render::ColorMode::kRgb);
    view.set_layer_color_mode("input", render::ColorMode::kRgb);
    QVERIFY(view.layer_color_mode("input") == before);
  }

 private:
  pipeline::PluginRegistry registry_;
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;
  double cursor_ = 0.0;
};

std::unique_ptr<QObject> make_viewing_test() { return std::make_unique<ViewingTest>(); }

}  // namespace agrimap::gui_test

#include "viewing_test.moc"
