// The main window end to end: opening cturtle, the generated parameter panel, validation
// messages, a background run that leaves the UI responsive, and the `agrimap` binary's
// --screenshot mode as a separate process.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QProcess>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUrl>

#include "gui_test_classes.h"
#include "gui_test_util.h"
#include "model/cloud.h"
#include "render/vtk_view.h"
#include "test_pipeline.h"
#include "window_fixture.h"
#include "workbench/dataset_dock.h"
#include "workbench/inspector_dock.h"
#include "workbench/layers_dock.h"
#include "workbench/log_dock.h"
#include "workbench/main_window.h"
#include "workbench/param_editors.h"
#include "workbench/param_panel.h"
#include "workbench/pipeline_dock.h"
#include "workbench/session_worker.h"
#include "workbench/status_panel.h"

namespace agrimap::gui_test {

using workbench::MainWindow;

class WorkbenchTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { add_test_plugin(registry_); }

  void init() {
    window_ = make_window(registry_);
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void opens_cturtle_and_shows_it() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    QVERIFY(window_->open_file(cturtle_path()).ok());
    QCOMPARE(window_->dataset_dock()->stream_rows(), 1);
    render::VtkView& view = *window_->view();
    QVERIFY(view.has_layer("input"));
    QVERIFY(wait_full_frame(view));
    QCOMPARE(view.drawn_points(), std::size_t{167198});
    const QImage gl = view.grabFramebuffer();
    save_screenshot(gl, "workbench-view-cturtle.png");
    const double share = share_differing(gl, view.background());
    qInfo("3D view: %.1f %% of pixels differ from the background", 100 * share);
    QVERIFY2(share > 0.02, "the 3D view shows (almost) only background");
    const QImage shot = window_->screenshot();
    save_screenshot(shot, "workbench-cturtle.png");
    QCOMPARE(shot.size(), window_->size());
    const QRect area(view.mapTo(window_.get(), QPoint(0, 0)), view.size());
    QVERIFY(share_differing(shot.copy(area), view.background()) > 0.02);
  }

  void dropping_a_file_opens_it() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(cturtle_path())});
    QDragEnterEvent enter(QPoint(700, 400), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(700, 400), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    QCOMPARE(window_->dataset_dock()->stream_rows(), 1);
    QVERIFY(window_->view()->has_layer("input"));
  }

  void open_errors_name_the_file() {
    const Status st = window_->open_file("/nonexistent/field.pcd");
    QVERIFY(!st.ok());
    QVERIFY2(QString::fromStdString(st.error()).contains("field.pcd"), st.error().c_str());
    QVERIFY(window_->log_dock()->text().contains("field.pcd"));
  }

  void log_warnings_stand_out_and_are_counted() {
    workbench::LogDock dock;
    const QColor plain = dock.palette().color(QPalette::Text);
    dock.append(static_cast<int>(pipeline::LogLevel::kInfo), "global_slam", "909 nodes");
    QCOMPARE(dock.windowTitle(), QString("Log"));
    dock.append(static_cast<int>(pipeline::LogLevel::kWarning), "global_slam", "57 of 909 scans");
    dock.append(static_cast<int>(pipeline::LogLevel::kInfo), "map", "path 81.2 m");
    dock.append(static_cast<int>(pipeline::LogLevel::kError), "export", "disk full");
    dock.append(static_cast<int>(pipeline::LogLevel::kDebug), "map", "hidden");
    QCOMPARE(dock.text().count('\n'), 3);  // four lines, the debug one kept out
    QVERIFY(dock.text().contains("57 of 909 scans"));
    QCOMPARE(dock.line_colour(0), plain);
    QCOMPARE(dock.line_colour(1), QColor(0xb2, 0x6a, 0x00));
    QCOMPARE(dock.line_colour(2), plain);  // not amber: the colour does not run on
    QCOMPARE(dock.line_colour(3), QColor(0xd3, 0x2f, 0x2f));
    QCOMPARE(dock.warnings(), 1);
    QCOMPARE(dock.errors(), 1);
    QCOMPARE(dock.windowTitle(), QString("Log (warnings 1, errors 1)"));
  }

  void parameter_panel_is_generated_from_the_table() {
    auto* dock = window_->pipeline_dock();
    QVERIFY(dock->select_pipeline("gui_test"));
    workbench::ParamPanel* panel = dock->panel();
    QCOMPARE(panel->field_count(), std::size_t{8});
    QVERIFY(panel->editor("flag")->findChild<QCheckBox*>());
    QCOMPARE(panel->editor("a")->findChild<QSpinBox*>()->maximum(), 10);
    auto* delay = panel->editor("delay")->findChild<QDoubleSpinBox*>();
    QCOMPARE(delay->suffix(), QString(" s"));
    QCOMPARE(delay->maximum(), 30.0);
    QCOMPARE(panel->editor("mode")->findChild<QComboBox*>()->count(), 2);
    QVERIFY(panel->editor("note")->findChild<QLineEdit*>());
    QVERIFY(panel->editor("file")->findChild<QToolButton*>());
    QCOMPARE(panel->editor("roi")->findChildren<QDoubleSpinBox*>().size(), 6);
    QVERIFY(panel->editor("b")->toolTip().contains("must exceed a"));
    QVERIFY(!dock->select_pipeline("no_such_pipeline"));
  }

  void refused_values_show_a_message_beside_the_field() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    QVERIFY(window_->open_file(cturtle_path()).ok());
    auto* dock = window_->pipeline_dock();
    QVERIFY(dock->select_pipeline("gui_test"));
    QTRY_VERIFY(dock->session_ready());
    // The user sets a = 9 while b = 5: the cross-field check refuses it.
    dock->panel()->editor("a")->findChild<QSpinBox*>()->setValue(9);
    QTRY_VERIFY_WITH_TIMEOUT(!dock->panel()->message("b").isEmpty(), 10000);
    QVERIFY(dock->panel()->message("b").contains("greater"));
    QCOMPARE(std::get<std::int64_t>(dock->values().at("a")), std::int64_t{2});  // unchanged
    // A valid value clears the message and is applied.
    dock->panel()->editor("a")->findChild<QSpinBox*>()->setValue(3);
    QTRY_VERIFY_WITH_TIMEOUT(std::get<std::int64_t>(dock->values().at("a")) == 3, 10000);
    QVERIFY(dock->panel()->message("a").isEmpty());
  }

  void overrides_are_validated_together() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    QVERIFY(window_->open_file(cturtle_path()).ok());
    auto* dock = window_->pipeline_dock();
    QVERIFY(dock->select_pipeline("gui_test"));
    // a=7 alone would fail "b > a" (b is 5); with b=9 in the same call it is fine.
    QVERIFY(dock->apply_overrides({"a=7", "b=9"}).empty());
    QCOMPARE(std::get<std::int64_t>(dock->values().at("a")), std::int64_t{7});
    QCOMPARE(dock->panel()->editor("b")->findChild<QSpinBox*>()->value(), 9);
    const auto issues = dock->apply_overrides({"a=9"});
    QCOMPARE(issues.size(), std::size_t{1});
    QCOMPARE(issues[0].key, std::string("b"));
    QVERIFY(!dock->apply_overrides({"delay=-1"}).empty());  // below its minimum
    QCOMPARE(std::get<std::int64_t>(dock->values().at("a")), std::int64_t{7});
  }

  void a_run_leaves_the_ui_responsive_and_shows_products() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    QVERIFY(window_->open_file(cturtle_path()).ok());
    auto* dock = window_->pipeline_dock();
    QVERIFY(dock->select_pipeline("gui_test"));
    QVERIFY(dock->apply_overrides({"delay=1.5"}).empty());
    QVERIFY(!dock->apply_overrides({"no_such_key=1"}).empty());
    QTRY_VERIFY(dock->session_ready());

    int ticks = 0;
    QTimer ticker;
    connect(&ticker, &QTimer::timeout, [&ticks] { ++ticks; });
    ticker.start(20);
    // Queued to the UI thread like MainWindow's own handler, and connected after it, so when
    // this runs the products are already layers (a QSignalSpy would record on the worker).
    bool done = false;
    connect(window_->worker(), &workbench::SessionWorker::stopped, window_.get(),
            [&done](const workbench::SessionSnapshot&, const workbench::SessionResult& r) {
              done = done || r.state == pipeline::RunState::kDone;
            });
    dock->run();
    QTRY_VERIFY_WITH_TIMEOUT(done, 30000);
    ticker.stop();
    // 1.5 s of work on the worker: the UI thread's 20 ms timer kept firing meanwhile.
    qInfo("UI timer ticks during a 1.5 s run: %d", ticks);
    QVERIFY(ticks > 20);
    render::VtkView& view = *window_->view();
    QVERIFY(view.has_layer("copy"));
    QVERIFY(window_->log_dock()->text().contains("copied 83599 points"));
    // The result is shown; the file's cloud and the frame input ("cloud") start hidden.
    QVERIFY(view.layer_visible("copy"));
    QVERIFY(!view.layer_visible("input"));
    QVERIFY(view.has_layer("cloud") && !view.layer_visible("cloud"));
    QVERIFY(wait_full_frame(view));
    QCOMPARE(view.drawn_points(), std::size_t{83599});
  }

  void status_bar_numbers_have_no_digit_grouping() {
    // A GPS-week stamp and UTM coordinates: the locale's decimal separator, no grouping
    // ("t = 1,282,836,406.79 s" is hard to read and looks like a list).
    const QLocale saved;
    PointCloudFrame frame;
    frame.stamp = 1282836406.79;
    frame.cloud = std::make_shared<Cloud>();
    workbench::SessionSnapshot s;
    s.products["cloud"] = pipeline::Product::make(frame, 1);
    workbench::StatusPanel& status = *window_->status_panel();
    const std::pair<QLocale, QStringList> cases[] = {
        {QLocale(QLocale::English, QLocale::UnitedStates),
         {"t = 1282836406.79 s", "x 383012.25 m, y 5813456.50 m"}},
        {QLocale(QLocale::German, QLocale::Germany),
         {"t = 1282836406,79 s", "x 383012,25 m, y 5813456,50 m"}}};
    for (const auto& [locale, want] : cases) {
      QLocale::setDefault(locale);
      status.show_snapshot(s, 0.0);
      status.show_cursor(QPointF(383012.25, 5813456.5));
      QCOMPARE(status.time_text(), want[0]);
      QCOMPARE(status.cursor_text(), want[1]);
    }
    QLocale::setDefault(saved);
    // In the workbench the time is seconds since the recording's first frame, as on the
    // timeline.
    status.show_snapshot(s, 1282836400.0);
    QCOMPARE(status.time_text(),
             QLocale().decimalPoint() == "," ? QString("t = 6,79 s") : QString("t = 6.79 s"));
  }

  void ghost_caption_is_not_clipped_at_1400_by_900() {
    // The caption as ViewController writes it for a long recording (a GPS-week stamp), in the
    // 1400x900 window of this test: every line must get its height.
    QLabel* caption = window_->inspector_dock()->findChild<QLabel*>("ghost_caption");
    QVERIFY(caption);
    window_->inspector_dock()->set_ghost_text(
        "Frame 1234 at 1282836406.79 s: matched at x 123.45 m, y -67.89 m, yaw -123.4°; "
        "108796 points in cyan over the map.");
    // The demo project's window left the Inspector short: the caption's box was squeezed to
    // a line and a half. Give the Layers dock all the right column it can take to squeeze the
    // Inspector to its minimum height.
    window_->resizeDocks({window_->layers_dock(), window_->inspector_dock()}, {860, 40},
                         Qt::Vertical);
    QTest::qWait(50);
    QCoreApplication::processEvents();
    save_screenshot(window_->screenshot().copy(window_->inspector_dock()->geometry()),
                    "inspector-1400x900.png");
    const int need = caption->heightForWidth(caption->width());
    qInfo("ghost caption: %d x %d px, its text needs %d px", caption->width(), caption->height(),
          need);
    QVERIFY(caption->isVisible());
    QVERIFY2(need > 2 * caption->fontMetrics().lineSpacing(), "the caption is not wrapped");
    QVERIFY2(caption->height() >= need, "the ghost caption is clipped");
  }

  void command_line_screenshot() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    const QString out = QStringLiteral(AGRIMAP_SCREENSHOT_DIR) + "/cli-cturtle.png";
    QFile::remove(out);
    QProcess p;
    p.start(QStringLiteral(AGRIMAP_GUI_BINARY), {"--open", cturtle_path(), "--screenshot", out});
    QVERIFY(p.waitForFinished(180000));
    const QByteArray err = p.readAllStandardError();
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, err.constData());
    const QImage shot(out);
    QVERIFY2(!shot.isNull(), "no PNG written");
    QVERIFY(shot.width() >= 800 && shot.height() >= 600);
    // The middle of the window is the 3D view.
    const QRect middle(shot.width() / 3, shot.height() / 4, shot.width() / 3, shot.height() / 3);
    QVERIFY(share_differing(shot.copy(middle), QColor(24, 26, 31)) > 0.02);

    QProcess bad;
    bad.start(QStringLiteral(AGRIMAP_GUI_BINARY),
              {"--open", "/nonexistent/x.pcd", "--screenshot", out + ".bad.png"});
    QVERIFY(bad.waitForFinished(60000));
    QVERIFY(bad.exitCode() != 0);
    QVERIFY(bad.readAllStandardError().contains("x.pcd"));
    QProcess unknown;
    unknown.start(QStringLiteral(AGRIMAP_GUI_BINARY),
                  {"--open", cturtle_path(), "--pipeline", "no_such_pipeline", "--screenshot",
                   out + ".bad.png"});
    QVERIFY(unknown.waitForFinished(60000));
    QVERIFY(unknown.exitCode() != 0);
    QVERIFY(unknown.readAllStandardError().contains("no_such_pipeline"));
    QVERIFY(!QFile::exists(out + ".bad.png"));
  }

 private:
  pipeline::PluginRegistry registry_;
  std::unique_ptr<MainWindow> window_;
};

std::unique_ptr<QObject> make_workbench_test() { return std::make_unique<WorkbenchTest>(); }

}  // namespace agrimap::gui_test

#include "workbench_test.moc"
