// One run path for the CLI and the workbench: a recording with two PointCloud2 topics, a
// project that chooses the SECOND in its `streams`, run by `agrimap-cli run PROJECT --out` and
// by the workbench (project opened, run to the end, products exported through the export
// dialog's code). Both must write byte-identical files, and those must differ from a run on
// the first topic (the workbench once bound the first stream of each type, whatever the
// project said).
#include <QApplication>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <atomic>

#include "io/ros1/rosbag_writer.h"
#include "pipeline/project.h"
#include "pipeline/registry.h"
#include "render/vtk_view.h"
#include "workbench/export_dialog.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/pipeline_dock.h"
#include "workbench/project_controller.h"
#include "workbench/session_worker.h"
#include "workbench_run.h"

namespace agrimap::gui_test {
namespace {

using workbench::MainWindow;

QByteArray read_all(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A flat patch of nx x ny points 5 cm apart, starting at x0 [m].
PointCloudFrame patch(double stamp, int nx, int ny, float x0) {
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      PointXYZIRT p;
      p.x = x0 + 0.05f * static_cast<float>(i);
      p.y = 0.05f * static_cast<float>(j);
      p.z = 0.01f * static_cast<float>((i * 7 + j * 3) % 5);
      p.intensity = static_cast<float>(i + j);
      cloud->push_back(p);
    }
  }
  return {stamp, "lidar", cloud, {"x", "y", "z", "intensity"}};
}

}  // namespace

class StreamsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    registry_.load_directory(pipeline::default_plugin_dir());
    QVERIFY2(registry_.find_pipeline("cloud_preprocess"), "the cloud_preprocess plugin is missing");
    QVERIFY(dir_.isValid());
    // Two topics of the same type, different content: /points_a sorts first.
    io::Ros1BagContent content;
    for (int f = 0; f < 2; ++f) {
      content.clouds["/points_a"].push_back(patch(10.0 + 0.1 * f, 20, 20, 0.0f));
      content.clouds["/points_b"].push_back(patch(10.05 + 0.1 * f, 30, 12, 1.0f));
    }
    bag_ = dir_.filePath("two_clouds.bag");
    QVERIFY(io::write_ros1_bag(bag_.toStdString(), content).ok());
  }

  void cli_and_workbench_export_the_same_bytes_from_the_chosen_stream() {
    const QString second = write_project("second", "/points_b");
    const QString first = write_project("first", "/points_a");
    QVERIFY(run_cli(second, dir_.filePath("cli_b")));
    QVERIFY(run_cli(first, dir_.filePath("cli_a")));

    MainWindow window(registry_);
    window.set_error_dialogs(false);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const Status opened = window.projects()->open(second);
    QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
    const auto& streams = window.pipeline_dock()->streams();
    QCOMPARE(streams.count("cloud") ? streams.at("cloud") : std::string(),
             std::string("/points_b"));
    QVERIFY(run_to_end(window, 300000));
    const auto products = window.map_editor()->edited_products();
    QVERIFY(products.count("filtered"));
    std::atomic<bool> cancel{false};
    const QString gui_dir = dir_.filePath("gui_b");
    const auto summary = workbench::export_products(
        products, {{"filtered", workbench::export_formats(products.at("filtered"))}}, gui_dir, {},
        cancel);
    QVERIFY2(summary.errors.isEmpty(), qPrintable(summary.errors.join("; ")));

    for (const QString f : {"filtered.pcd", "filtered.ply"}) {
      const QByteArray gui = read_all(gui_dir + "/" + f);
      const QByteArray cli_b = read_all(dir_.filePath("cli_b/" + f));
      const QByteArray cli_a = read_all(dir_.filePath("cli_a/" + f));
      QVERIFY2(gui.size() > 1000, qPrintable(f + " is missing or nearly empty"));
      QVERIFY2(gui == cli_b, qPrintable(f + " differs between the workbench and agrimap-cli"));
      QVERIFY2(cli_a != cli_b, qPrintable(f + ": the two streams gave the same file"));
    }
    // The second topic's 360 points (minus what the filter drops) are in the export, not the
    // first topic's 400: the PCD header counts them.
    const QByteArray pcd = read_all(gui_dir + "/filtered.pcd");
    QVERIFY2(!pcd.contains("POINTS 400"), pcd.left(300).constData());
  }

 private:
  // A project on the bag with cloud_preprocess reading `topic`.
  QString write_project(const QString& name, const std::string& topic) {
    pipeline::Project p;
    p.inputs = {{bag_.toStdString(), ""}};
    p.streams = {{"cloud", topic}};
    p.pipeline_id = "cloud_preprocess";
    const QString path = dir_.filePath(name + ".agrimap.json");
    return pipeline::save_project(p, path.toStdString()).ok() ? path : QString();
  }

  bool run_cli(const QString& project, const QString& out) {
    QProcess cli;
    cli.setProcessChannelMode(QProcess::MergedChannels);
    cli.start(AGRIMAP_CLI_BINARY, {"run", project, "-q", "--out", out});
    if (!cli.waitForFinished(300000) || cli.exitCode() != 0) {
      qWarning("agrimap-cli run %s: %s", qPrintable(project), cli.readAll().constData());
      return false;
    }
    return true;
  }

  pipeline::PluginRegistry registry_;
  QTemporaryDir dir_;
  QString bag_;
};

}  // namespace agrimap::gui_test

int main(int argc, char** argv) {
  agrimap::render::set_default_surface_format();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("agrimap-gui-test");  // keeps the user's QSettings apart
  agrimap::gui_test::StreamsTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "streams_test.moc"
