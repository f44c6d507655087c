// The editing half of the workbench end to end, on a real recording (the CCNY laser bag) run
// through the real cartographer2d_scan plugin: a project opened, run, and shown in the 2D
// map tab; a brush stroke, a line and a row-gap fill drawn with the mouse, undone and redone
// with Ctrl+Z / Ctrl+Shift+Z; the unsaved-changes prompt; the project saved and run by
// `agrimap-cli run`, whose products must equal the workbench's byte for byte; and the export
// dialog. Screenshots of each state go to AGRIMAP_SCREENSHOT_DIR as edit-*.png.
#include <QApplication>
#include <QDir>
#include <QProcess>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <atomic>
#include <fstream>

#include "edit/edit_json.h"
#include "gui_test_util.h"
#include "io/grid/grid_map_io.h"
#include "pipeline/project.h"
#include "render/map_view.h"
#include "workbench/export_dialog.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/project_controller.h"
#include "workbench/session_worker.h"
#include "workbench/settings_dialog.h"
#include "workbench/status_panel.h"
#include "workbench_run.h"

namespace agrimap::gui_test {

using workbench::MainWindow;
using workbench::MapEditor;

namespace {

QString bag_path() { return shared_data_path("bags/ccny_laser_scan_matcher_demo.bag"); }

QByteArray read_all(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class EditTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    // Without the shared data, every function but the settings one skips on its own.
    if (!shared_data_present()) return;
    registry_.load_directory(pipeline::default_plugin_dir());
    QVERIFY2(registry_.find_pipeline("cartographer2d_scan"), "the afpcp_slam plugin is missing");
    QVERIFY(dir_.isValid());
    // A project as an operator starts it: the recording and the pipeline, no edits yet.
    pipeline::Project p;
    p.inputs = {{bag_path().toStdString(), ""}};
    p.pipeline_id = "cartographer2d_scan";
    project_ = dir_.filePath("start.agrimap.json");
    QVERIFY(pipeline::save_project(p, project_.toStdString()).ok());

    window_ = std::make_unique<MainWindow>(registry_);
    window_->set_error_dialogs(false);
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->activateWindow();  // window shortcuts (Ctrl+Z) need the active window
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->projects()->open(project_).ok());
    QVERIFY(!window_->projects()->dirty());
    QVERIFY(run_to_end());
    editor_ = window_->map_editor();
    window_->views()->setCurrentWidget(editor_);
    QTRY_COMPARE(editor_->product(), std::string("map"));
    base_ = *editor_->view()->grid();
  }

  void cleanupTestCase() { window_.reset(); }

  void shows_the_map_with_trajectory() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    render::MapView* view = editor_->view();
    view->fit();
    QApplication::processEvents();
    const QImage shot = window_->screenshot();
    save_screenshot(shot, "edit-map.png");
    // The grid's free (white) and occupied (black) cells are on screen.
    const QImage v = view->grab().toImage();
    int white = 0, black = 0;
    for (int y = 0; y < v.height(); y += 2) {
      for (int x = 0; x < v.width(); x += 2) {
        const QRgb c = v.pixel(x, y);
        white += qRed(c) > 225 && qGreen(c) > 225 && qBlue(c) > 225;  // free
        black += qRed(c) < 60 && qGreen(c) < 60 && qBlue(c) < 60;     // occupied
      }
    }
    qInfo("map view: %d white and %d black samples", white, black);
    QVERIFY(white > 1000);
    QVERIFY(black > 50);
    // The cursor's map coordinates in the status bar.
    const QPointF at = view->to_widget(QPointF(1.0, -2.0));
    QTest::mouseMove(view, at.toPoint());
    QTRY_VERIFY(window_->status_panel()->cursor_text().contains("1"));
    QVERIFY(window_->status_panel()->frame_text().contains("/"));
  }

  void brush_stroke_undo_redo() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    render::MapView* view = editor_->view();
    editor_->set_tool(MapEditor::Tool::kBrush);
    editor_->settings().radius = 0.1;
    const auto px = [view](double x, double y) { return view->to_widget(QPointF(x, y)).toPoint(); };
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, px(-1.0, -1.0));
    for (double x = -0.9; x <= 1.0; x += 0.1) QTest::mouseMove(view, px(x, -1.0));
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, px(1.0, -1.0));
    QCOMPARE(editor_->undo_stack()->count(), 1);
    QCOMPARE(editor_->edits().size(), std::size_t{1});
    const OccupancyGrid* g = view->grid();
    QCOMPARE(int(g->value_at({0.0, -1.0})), 100);
    QCOMPARE(int(g->value_at({0.0, -1.08})), 100);  // within the 0.1 m radius
    const int changed = changed_cells();
    qInfo("the stroke changed %d cells", changed);
    QVERIFY(changed > 20);
    QVERIFY(window_->projects()->dirty());
    QVERIFY(window_->windowTitle().contains("*"));
    save_screenshot(window_->screenshot(), "edit-brush.png");

    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(editor_->edits().size(), std::size_t{0});
    QCOMPARE(changed_cells(), 0);
    save_screenshot(window_->screenshot(), "edit-undo.png");
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(editor_->edits().size(), std::size_t{1});
    QCOMPARE(changed_cells(), changed);
  }

  void line_and_row_gaps() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    render::MapView* view = editor_->view();
    const auto px = [view](double x, double y) { return view->to_widget(QPointF(x, y)).toPoint(); };
    editor_->set_tool(MapEditor::Tool::kLine);
    editor_->settings().value = edit::CellValue::kFree;
    editor_->settings().radius = 0.0;
    // Cell edges lie on multiples of 0.05 m from the origin (-4.2, -6.65): draw and probe
    // inside cells, since a mouse position is only good to a pixel (~0.01 m here).
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, px(0.52, -3.0));
    QTest::mouseMove(view, px(0.52, -2.0));
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, px(0.52, -2.0));
    QCOMPARE(editor_->edits().size(), std::size_t{2});
    QCOMPARE(int(view->grid()->value_at({0.52, -2.5})), 0);

    // A row polygon across the stroke, with a gap punched in the stroke by a free line.
    editor_->settings().value = edit::CellValue::kFree;
    editor_->settings().radius = 0.0;
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, px(0.02, -1.5));
    QTest::mouseMove(view, px(0.02, -0.5));
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, px(0.02, -0.5));
    const Eigen::Vector2d gap(0.02, -1.02);
    QCOMPARE(int(view->grid()->value_at(gap)), 0);
    editor_->set_tool(MapEditor::Tool::kRowGaps);
    editor_->settings().max_gap = 0.3;
    for (const auto& [x, y] : {std::pair{-0.8, -1.04}, {0.8, -1.04}, {0.8, -0.96}, {-0.8, -0.96}}) {
      QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, px(x, y));
    }
    QCOMPARE(editor_->row_tool()->corners(), std::size_t{4});
    save_screenshot(window_->screenshot(), "edit-row-polygon.png");
    QTest::keyClick(view, Qt::Key_Return);
    QCOMPARE(editor_->edits().size(), std::size_t{4});
    QCOMPARE(int(view->grid()->value_at(gap)), 100);  // the gap is closed again
    save_screenshot(window_->screenshot(), "edit-row-gaps.png");
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(int(view->grid()->value_at(gap)), 0);
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(int(view->grid()->value_at(gap)), 100);
  }

  void unsaved_changes_prompt() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    workbench::ProjectController* projects = window_->projects();
    QVERIFY(projects->dirty());
    projects->set_prompt_answer(QMessageBox::Cancel);
    QVERIFY(!projects->confirm_discard());
    projects->set_prompt_answer(QMessageBox::Discard);
    QVERIFY(projects->confirm_discard());
    projects->set_prompt_answer(std::nullopt);
  }

  void saved_project_runs_headless_to_the_same_products() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    changed_before_save_ = changed_cells();
    const QString saved = dir_.filePath("edited.agrimap.json");
    QVERIFY(window_->projects()->save(saved).ok());
    QVERIFY(!window_->projects()->dirty());
    QVERIFY(!window_->windowTitle().contains("*"));
    QCOMPARE(window_->projects()->recent().value(0), QFileInfo(saved).absoluteFilePath());
    auto loaded = pipeline::load_project(
        saved.toStdString(), [this](const std::string& id) { return registry_.find_pipeline(id); });
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().c_str());
    QCOMPARE(loaded->edits.size(), std::size_t{4});

    // The workbench's products, edits applied, through the export code path.
    const QString gui_dir = dir_.filePath("gui"), cli_dir = dir_.filePath("cli");
    std::atomic<bool> cancel{false};
    const auto summary = workbench::export_products(
        editor_->edited_products(),
        {{"map", workbench::export_formats(editor_->edited_products().at("map"))},
         {"trajectory", workbench::export_formats(editor_->edited_products().at("trajectory"))}},
        gui_dir, {}, cancel);
    QVERIFY2(summary.errors.isEmpty(), qPrintable(summary.errors.join("; ")));
    QCOMPARE(summary.written.size(), 6);  // pgm yaml tif + tum csv geojson

    QProcess cli;
    cli.setProcessChannelMode(QProcess::MergedChannels);
    cli.start(AGRIMAP_CLI_BINARY, {"run", saved, "-q", "--out", cli_dir});
    QVERIFY(cli.waitForFinished(600000));
    QVERIFY2(cli.exitCode() == 0, cli.readAll().constData());
    for (const QString f : {"map.pgm", "trajectory.csv"}) {
      const QByteArray a = read_all(gui_dir + "/" + f), b = read_all(cli_dir + "/" + f);
      QVERIFY2(!a.isEmpty(), qPrintable(f));
      QVERIFY2(a == b, qPrintable(f + " differs between the workbench and agrimap-cli run"));
    }
    // The CLI's map is the edited one.
    auto plain = io::format_pgm(base_);
    QVERIFY(plain.ok());
    QVERIFY(read_all(cli_dir + "/map.pgm") != QByteArray::fromStdString(*plain));

    // Reopened, the project brings its edits back (applied on the next run's products).
    QVERIFY(window_->projects()->open(saved).ok());
    QCOMPARE(editor_->edits().size(), std::size_t{4});
    QCOMPARE(editor_->undo_stack()->count(), 0);
  }

  void edits_apply_again_after_a_rerun() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    // The reopened project's edits wait for products; a run brings them back on the map.
    QVERIFY(run_to_end());
    QTRY_VERIFY(editor_->view()->grid() != nullptr);
    QCOMPARE(int(editor_->view()->grid()->value_at({0.02, -1.02})), 100);
    QCOMPARE(int(editor_->view()->grid()->value_at({0.52, -2.5})), 0);
    QCOMPARE(changed_cells(), changed_before_save_);
    QVERIFY(!window_->projects()->dirty());
  }

  void export_dialog_writes_the_chosen_formats() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    workbench::ExportDialog dialog(editor_->edited_products(), {"map"}, {}, window_.get());
    const QString out = dir_.filePath("export");
    dialog.set_folder(out);
    dialog.select({"map"});
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    const auto choices = dialog.choices();
    QCOMPARE(choices.size(), std::size_t{1});
    const auto summary = dialog.run();
    QVERIFY2(summary.errors.isEmpty(), qPrintable(summary.errors.join("; ")));
    QCOMPARE(summary.written.size(), 3);  // map.pgm, map.yaml, map.tif
    QVERIFY(QFile::exists(out + "/map.pgm") && QFile::exists(out + "/map.tif"));
    QVERIFY(!QFile::exists(out + "/trajectory.csv"));
    QVERIFY(dialog.summary_text().contains("map.yaml"));
    QCOMPARE(
        QDir(out).entryList(QDir::Files | QDir::Hidden | QDir::Dirs | QDir::NoDotAndDotDot).size(),
        3);  // no staging folder left behind
    save_screenshot(dialog.grab().toImage(), "edit-export.png");
    // Only GeoTIFF ticked: run::export_product is asked for map.tif alone (--formats map.tif).
    const auto formats = workbench::export_formats(editor_->edited_products().at("map"));
    QCOMPARE(formats.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(formats[1].name), QString("tif"));
    std::atomic<bool> cancel{false};
    const QString tif_only = dir_.filePath("export_tif");
    const auto tif = workbench::export_products(editor_->edited_products(), {{"map", {formats[1]}}},
                                                tif_only, {}, cancel);
    QVERIFY2(tif.errors.isEmpty(), qPrintable(tif.errors.join("; ")));
    QCOMPARE(tif.written, QStringList{tif_only + "/map.tif"});
    QCOMPARE(
        QDir(tif_only).entryList(QDir::Files | QDir::Hidden | QDir::Dirs | QDir::NoDotAndDotDot),
        QStringList{"map.tif"});
  }

  void keyboard_shortcuts_reset_and_step() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    window_->worker()->wait_idle();
    QTRY_VERIFY(!window_->worker()->busy());
    QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier);  // Reset
    window_->worker()->wait_idle();
    QTRY_VERIFY(!window_->worker()->busy());  // its end reaches the UI thread queued
    QTRY_COMPARE(window_->status_panel()->frame_text(), QString("frame 0/360"));
    QTest::keyClick(window_.get(), Qt::Key_F10);  // Step
    window_->worker()->wait_idle();
    QTRY_COMPARE(window_->status_panel()->frame_text(), QString("frame 1/360"));
    QVERIFY(window_->status_panel()->time_text().contains("s"));
  }

  void language_is_chosen_in_the_settings() {
    workbench::SettingsDialog dialog(window_.get());
    dialog.set_language("zh_CN");
    dialog.save();
    QCOMPARE(workbench::saved_language(), QString("zh_CN"));
    QCOMPARE(workbench::SettingsDialog().language(), QString("zh_CN"));
    dialog.set_language("");
    dialog.save();
    QCOMPARE(workbench::saved_language(), QString());
  }

 private:
  bool run_to_end() { return gui_test::run_to_end(*window_); }

  int changed_cells() const {
    const OccupancyGrid* g = editor_->view()->grid();
    int n = 0;
    for (std::size_t i = 0; i < g->data.size(); ++i) n += g->data[i] != base_.data[i];
    return n;
  }

  pipeline::PluginRegistry registry_;
  QTemporaryDir dir_;
  QString project_;
  std::unique_ptr<MainWindow> window_;
  MapEditor* editor_ = nullptr;
  OccupancyGrid base_;
  int changed_before_save_ = 0;
};

std::unique_ptr<QObject> make_edit_test() { return std::make_unique<EditTest>(); }

}  // namespace agrimap::gui_test

#include "edit_test.moc"
