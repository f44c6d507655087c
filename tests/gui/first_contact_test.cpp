// A new user's first minute (first-contact issue, item 4): opening a file offers only the
// pipelines that can run on it (the others greyed, the reason as tooltip), preselects the best
// fit, and keeps the simulators apart (after a separator, and under File > Simulate); item 9:
// "Colour by" applies to a visible layer and names it; item 11: plugin texts are translated.
// Also `agrimap --help` without a display.
#include <QComboBox>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QTest>
#include <QTranslator>

#include "gui_test_classes.h"
#include "gui_test_util.h"
#include "render/map_view.h"
#include "render/vtk_view.h"
#include "window_fixture.h"
#include "workbench/layers_dock.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/pipeline_dock.h"
#include "workbench/plugin_text.h"
#include "workbench/session_worker.h"

namespace agrimap::gui_test {

class FirstContactTest : public QObject {
  Q_OBJECT

  QComboBox* methods() { return window_->pipeline_dock()->findChild<QComboBox*>("pipeline"); }
  QStandardItem* item(const QString& id) {
    auto* model = qobject_cast<QStandardItemModel*>(methods()->model());
    const int row = methods()->findData(id);
    return model && row >= 0 ? model->item(row) : nullptr;
  }
  void open(const QString& path) {
    QVERIFY(window_->open_file(path).ok());
    while (window_->worker()->busy()) QTest::qWait(20);
  }

 private slots:
  void initTestCase() {
    registry_.load_directory(AGRIMAP_PLUGIN_DIR);
    if (!registry_.find_pipeline("cartographer2d_scan") ||
        !registry_.find_pipeline("cloud_preprocess") || !registry_.find_pipeline("agrisim_uav")) {
      QFAIL("the afpcp_slam, cloud_preprocess and agrisim plugins were not found");
    }
    window_ = make_window(registry_);
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanupTestCase() { window_.reset(); }

  void simulators_come_after_the_methods_and_under_file_simulate() {
    const int sim = methods()->findData("agrisim_uav");
    const int method = methods()->findData("cloud_preprocess");
    QVERIFY(sim > method && method >= 0);
    QVERIFY(methods()->itemText(sim).endsWith("(simulator)"));
    QMenu* simulate = nullptr;
    for (QAction* a : window_->menuBar()->actions()) {
      if (!a->menu()) continue;
      for (QAction* b : a->menu()->actions()) {
        if (b->menu() && b->text().remove('&') == "Simulate") simulate = b->menu();
      }
    }
    QVERIFY(simulate);
    QAction* uav = nullptr;
    for (QAction* a : simulate->actions()) {
      if (a->text() == QString::fromStdString(registry_.find_pipeline("agrisim_uav")->label)) {
        uav = a;
      }
    }
    QVERIFY(uav);
    uav->trigger();
    QCOMPARE(window_->pipeline_dock()->pipeline_id(), std::string("agrisim_uav"));
    while (window_->worker()->busy()) QTest::qWait(20);
  }

  void a_laser_bag_preselects_2d_slam_and_greys_the_cloud_methods() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    open(shared_data_path("bags/ccny_laser_scan_matcher_demo.bag"));
    QCOMPARE(window_->pipeline_dock()->pipeline_id(), std::string("cartographer2d_scan"));
    QStandardItem* afpcp = item("afpcp");
    QVERIFY(afpcp && !afpcp->isEnabled());
    QVERIFY2(afpcp->toolTip().contains("needs a PointCloud2 stream"), qPrintable(afpcp->toolTip()));
    QVERIFY(item("cartographer2d_scan")->isEnabled());
    QVERIFY(item("agrisim_uav")->isEnabled());  // a simulator needs no file
    // Item 5: the first scan is shown at once, as points, before anything runs.
    QVERIFY(window_->view()->has_layer("input"));
    QVERIFY(wait_full_frame(*window_->view()));
    QVERIFY(window_->view()->drawn_points() > 600);  // 681 beams, a few without a return
    // ... and on the Map tab, framed, before any map exists.
    render::MapView* map = window_->map_editor()->view();
    QVERIFY2(map->overlay_point_count() > 600,
             qPrintable(QString::number(map->overlay_point_count())));
    save_screenshot(window_->screenshot(), "first-contact-laser-bag.png");
  }

  void a_single_cloud_preselects_cloud_preprocess() {
    open(AGRIMAP_DEMO_CLOUD);
    QCOMPARE(window_->pipeline_dock()->pipeline_id(), std::string("cloud_preprocess"));
    QVERIFY(item("cartographer2d_scan") && !item("cartographer2d_scan")->isEnabled());
    QVERIFY(!item("afpcp")->isEnabled());  // AF-PCP needs wheel odometry as well
    QVERIFY2(item("afpcp")->toolTip().contains("needs an Odometry stream"),
             qPrintable(item("afpcp")->toolTip()));
    // Item 9: after the run the input is hidden under the result; "Colour by" moves to a
    // layer the user sees and names it.
    QSignalSpy stopped(window_->worker(), &workbench::SessionWorker::stopped);
    window_->pipeline_dock()->run();
    // The spy's connection is direct: a run that ends before wait() starts is counted
    // already, and wait() would wait for a second one.
    QTRY_VERIFY_WITH_TIMEOUT(!stopped.isEmpty(), 120000);
    while (window_->worker()->busy()) QTest::qWait(20);
    QListWidgetItem* layer = window_->layers_dock()->list()->currentItem();
    QVERIFY(layer);
    QVERIFY2(layer->checkState() == Qt::Checked, qPrintable(layer->text()));
    QVERIFY(layer->text() != "input");
    QCOMPARE(window_->layers_dock()->colour_label(), "Colour " + layer->text() + " by");
  }

  void a_las_tile_can_be_coloured_by_its_classes() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    // Item 8: mvk-thin.las carries ASPRS classes (ground 2, ...): "Class" is offered and
    // ground points are drawn brown.
    open(shared_data_path("aerial/mvk-thin.las"));
    render::VtkView& view = *window_->view();
    QVERIFY(view.layer_has_classes("input"));
    auto* colour = window_->layers_dock()->colour_box();
    auto* model = qobject_cast<QStandardItemModel*>(colour->model());
    const int row = colour->findData(static_cast<int>(render::ColorMode::kClass));
    QVERIFY(model && row >= 0 && model->item(row)->isEnabled());
    colour->setCurrentIndex(row);
    emit colour->activated(row);
    QVERIFY(view.layer_color_mode("input") == render::ColorMode::kClass);
    view.reset_camera();
    QVERIFY(wait_full_frame(view));
    save_screenshot(window_->screenshot(), "view-las-classes.png");
    // A cloud without classes (the demo PCD) does not offer it.
    open(AGRIMAP_DEMO_CLOUD);
    QVERIFY(!view.layer_has_classes("input"));
    QVERIFY(!model->item(row)->isEnabled());
  }

  void plugin_texts_are_translated() {
    // Item 11: a pipeline's label and a parameter's label are the plugin table's English
    // source strings, shown in the UI language through the same .qm files.
    QTranslator german;
    QVERIFY(german.load("agrimap_de", AGRIMAP_TRANSLATIONS_DIR));
    QCoreApplication::installTranslator(&german);
    {
      auto window = make_window(registry_);
      QComboBox* choice = window->pipeline_dock()->findChild<QComboBox*>("pipeline");
      QCOMPARE(choice->itemText(choice->findData("cloud_preprocess")),
               QString("Punktwolken-Vorverarbeitung"));
      QCOMPARE(workbench::plugin_text("Voxel size"), QString("Voxelgröße"));
    }
    QCoreApplication::removeTranslator(&german);
    QCOMPARE(workbench::plugin_text("Voxel size"), QString("Voxel size"));
  }

  void help_needs_no_display() {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(AGRIMAP_GUI_BINARY), {"--help"});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
    const QByteArray out = p.readAllStandardOutput();
    QVERIFY2(out.contains("--tab") && out.contains("--screenshot"), out.constData());
  }

 private:
  pipeline::PluginRegistry registry_;
  std::unique_ptr<workbench::MainWindow> window_;
};

std::unique_ptr<QObject> make_first_contact_test() { return std::make_unique<FirstContactTest>(); }

}  // namespace agrimap::gui_test

#include "first_contact_test.moc"
