// View basics (first-contact issue, item 7): a wide cloud is framed whole, the ground grid
// has a stated spacing, the top-down view looks down with x right and y up, a click names the
// point under it (coordinates and attributes), two clicks measure a distance, the colour
// legend explains the colours, and the Map tab fits a map made while it was hidden.
#include <QAction>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include "gui_test_classes.h"
#include "gui_test_util.h"
#include "io/ros1/rosbag_writer.h"
#include "render/map_view.h"
#include "render/vtk_view.h"
#include "window_fixture.h"
#include "workbench/dataset_dock.h"
#include "workbench/imu_plot.h"
#include "workbench/layers_dock.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/pipeline_dock.h"
#include "workbench/session_worker.h"
#include "workbench/stream_layers.h"
#include "workbench/timeline.h"
#include "workbench/view_panel.h"

namespace agrimap::gui_test {
namespace {

// A 900 m x 100 m field of points 10 m apart, z rising 0..9 m along x: an aerial tile shape.
std::shared_ptr<PointCloudFrame> wide_field() {
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i <= 90; ++i) {
    for (int j = 0; j <= 10; ++j) {
      PointXYZIRT p;
      p.x = 10.f * i;
      p.y = 10.f * j;
      p.z = 0.1f * i;
      p.intensity = static_cast<float>(j);
      cloud->push_back(p);
    }
  }
  auto frame = std::make_shared<PointCloudFrame>();
  frame->cloud = cloud;
  frame->fields = {"x", "y", "z", "intensity"};
  frame->labels.assign(cloud->size(), 2);  // all ground
  frame->labels[0] = 5;                    // one high-vegetation point at (0, 0)
  return frame;
}

}  // namespace

class ViewBasicsTest : public QObject {
  Q_OBJECT

  render::VtkView& view() { return *window_->view(); }
  bool inside(const Eigen::Vector3d& p) {
    const auto px = view().world_to_widget(p);
    return px && px->x() >= 0 && px->y() >= 0 && px->x() <= view().width() &&
           px->y() <= view().height();
  }

 private slots:
  void initTestCase() {
    registry_.load_directory(AGRIMAP_PLUGIN_DIR);
    window_ = make_window(registry_);
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanupTestCase() { window_.reset(); }

  void a_wide_field_is_framed_whole_with_a_ground_grid() {
    view().set_cloud_layer("field", wide_field(), render::ColorMode::kHeight);
    view().reset_camera();
    QVERIFY(wait_full_frame(view()));
    // All four corners of the 900 m x 100 m field are on screen (VTK's own ResetCamera fits
    // the bounding sphere to the vertical angle and cut both ends of such a tile).
    for (const Eigen::Vector3d& c : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(900, 0, 9),
                                     Eigen::Vector3d(0, 100, 0), Eigen::Vector3d(900, 100, 9)}) {
      QVERIFY2(inside(c), qPrintable(QString("corner %1 %2").arg(c.x()).arg(c.y())));
    }
    // And it is not lost in the middle: the field spans most of the width.
    const double w =
        view().world_to_widget({900, 0, 9})->x() - view().world_to_widget({0, 0, 0})->x();
    QVERIFY2(w > 0.6 * view().width(), qPrintable(QString::number(w)));
    QCOMPARE(view().ground_grid_step(), 100.0);  // about ten cells across 900 m
    QVERIFY(view().ground_grid_visible());
    // The legend explains the height colours with their range.
    QVERIFY2(QString::fromStdString(view().legend_text()).startsWith("height [m] "),
             view().legend_text().c_str());
    save_screenshot(window_->screenshot(), "view-basics-wide-field.png");
  }

  void top_down_looks_down_with_x_right_and_y_up() {
    view().view_top_down();
    QVERIFY(wait_full_frame(view()));
    const QPointF a = *view().world_to_widget({0, 0, 0});
    const QPointF b = *view().world_to_widget({900, 100, 9});
    QVERIFY(b.x() > a.x() + 0.6 * view().width());  // x to the right, the field fills it
    QVERIFY(b.y() < a.y());                         // y up (widget y grows downwards)
  }

  void a_click_names_the_point_and_two_clicks_measure() {
    workbench::ViewPanel& panel = *window_->view_panel();
    const QSize size = view().size();
    const QPointF at = *view().world_to_widget({450, 50, 4.5});
    QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, at.toPoint());
    QTRY_VERIFY(panel.info().contains("x 450.000  y 50.000  z 4.500 m"));
    QVERIFY2(panel.info().contains("intensity 5") && panel.info().contains("class 2 ground"),
             qPrintable(panel.info()));
    panel.measure_action()->setChecked(true);
    QVERIFY(wait_full_frame(view()));
    QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier,
                      view().world_to_widget({100, 20, 1})->toPoint());
    QTRY_VERIFY(panel.info().contains("second point"));
    QVERIFY(wait_full_frame(view()));
    QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier,
                      view().world_to_widget({400, 60, 4})->toPoint());
    QTRY_VERIFY(panel.measured().has_value());
    const double truth = std::sqrt(300.0 * 300 + 40 * 40 + 3 * 3);
    QVERIFY2(std::abs(*panel.measured() - truth) < 1e-3, qPrintable(panel.info()));
    QCOMPARE(view().size(), size);  // the long texts did not resize the view
    QVERIFY(view().has_layer("measure"));
    save_screenshot(window_->screenshot(), "view-basics-measure.png");
    panel.measure_action()->setChecked(false);
    QVERIFY(!view().has_layer("measure"));
  }

  void the_class_legend_lists_the_classes_present() {
    view().set_layer_color_mode("field", render::ColorMode::kClass);
    view().set_legend_layer("field");
    QCOMPARE(QString::fromStdString(view().legend_text()),
             QString("2 ground\n5 high vegetation\n"));
    view().set_layer_color_mode("field", render::ColorMode::kSolid);
    QVERIFY(view().legend_text().empty());  // one colour needs no legend
    view().remove_layer("field");
  }

  void ticked_streams_are_shown_odometry_as_its_path_imu_as_a_plot() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    // Item 5: a bag with odometry, IMU and GPS and no cloud: before, the view stayed black.
    QVERIFY(window_->open_file(shared_data_path("bags/robot_localization_test1.bag")).ok());
    while (window_->worker()->busy()) QTest::qWait(20);
    workbench::DatasetDock& dock = *window_->dataset_dock();
    const QString odom = "/husky_velocity_controller/odom", imu = "/imu/data";
    dock.set_stream_shown(odom, true);
    QVERIFY(view().has_layer("path " + odom.toStdString()));
    double b[6];
    QVERIFY(view().scene_bounds(b));
    // The Husky drove a loop of tens of metres in 395 s.
    QVERIFY2(std::max(b[1] - b[0], b[3] - b[2]) > 10,
             qPrintable(QString("%1 x %2 m").arg(b[1] - b[0]).arg(b[3] - b[2])));
    dock.set_stream_shown(imu, true);
    QCOMPARE(dock.imu_plot()->series_count(), 1);
    QVERIFY(dock.imu_plot()->isVisible());
    view().reset_camera();
    QVERIFY(wait_full_frame(view()));
    save_screenshot(window_->screenshot(), "first-contact-odometry-imu.png");
    // GPS fixes have no drawing: said in the Log, and the tick is taken back.
    dock.set_stream_shown("/fix", true);
    QVERIFY(!dock.stream_shown("/fix"));
    dock.set_stream_shown(odom, false);
    QVERIFY(!view().has_layer("path " + odom.toStdString()));
    dock.set_stream_shown(imu, false);
    QCOMPARE(dock.imu_plot()->series_count(), 0);
  }

  void a_tf_stream_draws_base_link_in_its_fixed_frame() {
    // A robot driving a 10 m radius circle, odom -> base_link on /tf at 10 Hz for 31.4 s.
    QTemporaryDir dir;
    io::Ros1BagContent content;
    for (int i = 0; i <= 314; ++i) {
      StampedTransform t;
      t.stamp = 100.0 + 0.1 * i;
      t.parent = "odom";
      t.child = "base_link";
      const double a = 0.01 * i;
      t.T_parent_child.translation() = Eigen::Vector3d(10 * std::cos(a), 10 * std::sin(a), 0);
      content.tf.push_back(t);
    }
    const QString bag = dir.filePath("tf.bag");
    QVERIFY(io::write_ros1_bag(bag.toStdString(), content).ok());
    QVERIFY(window_->open_file(bag).ok());
    while (window_->worker()->busy()) QTest::qWait(20);
    window_->dataset_dock()->set_stream_shown("/tf", true);
    QVERIFY(view().has_layer("path /tf"));
    double b[6];
    QVERIFY(view().scene_bounds(b));
    QVERIFY2(std::abs(b[0] + 10) < 0.05 && std::abs(b[1] - 10) < 0.05 && std::abs(b[3] - 10) < 0.05,
             qPrintable(QString("x %1..%2 y %3..%4").arg(b[0]).arg(b[1]).arg(b[2]).arg(b[3])));
  }

  void a_ticked_scan_follows_the_timeline() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    QVERIFY(window_->open_file(shared_data_path("bags/ccny_laser_scan_matcher_demo.bag")).ok());
    while (window_->worker()->busy()) QTest::qWait(20);
    workbench::DatasetDock& dock = *window_->dataset_dock();
    dock.set_stream_shown("/scan", true);
    const std::string id = "stream /scan";
    QVERIFY(view().has_layer(id));
    workbench::StreamLayers& streams = *window_->stream_layers();
    workbench::Timeline& timeline = *dock.timeline();
    QVERIFY(std::abs(*streams.drawn_stamp("/scan") - timeline.start()) < 0.2);
    timeline.set_cursor(timeline.start() + 30.0);
    QVERIFY(view().has_layer(id));
    const double at = *streams.drawn_stamp("/scan") - timeline.start();
    QVERIFY2(at > 29.8 && at <= 30.0, qPrintable(QString::number(at)));  // at or before it
    dock.set_stream_shown("/scan", false);
    QVERIFY(!view().has_layer(id));
  }

  void the_map_tab_fits_a_map_made_while_it_was_hidden() {
    // A grid appears on the hidden Map tab (as a run's product would), then the tab is shown.
    GridGeometry g;
    g.resolution = 0.1;
    g.origin = {-20, -5, 0};
    g.width = 600;  // 60 m x 10 m
    g.height = 100;
    auto grid = std::make_shared<OccupancyGrid>(OccupancyGrid::make(g, 0));
    window_->views()->setCurrentIndex(0);
    render::MapView* map = window_->map_editor()->view();
    map->set_grid(grid);
    window_->views()->setCurrentIndex(1);
    QTRY_VERIFY(map->isVisible());
    QTest::qWait(50);
    const QPointF lo = map->to_widget({-20, -5}), hi = map->to_widget({40, 5});
    QVERIFY2(lo.x() >= 0 && hi.x() <= map->width() && hi.x() - lo.x() > 0.8 * map->width(),
             qPrintable(QString("%1 .. %2 of %3").arg(lo.x()).arg(hi.x()).arg(map->width())));
    window_->views()->setCurrentIndex(0);
  }

 private:
  pipeline::PluginRegistry registry_;
  std::unique_ptr<workbench::MainWindow> window_;
};

std::unique_ptr<QObject> make_view_basics_test() { return std::make_unique<ViewBasicsTest>(); }

}  // namespace agrimap::gui_test

#include "view_basics_test.moc"
