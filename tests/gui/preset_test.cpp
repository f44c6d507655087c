// Presets in the workbench: the Pipeline dock lists the pipeline's presets, choosing one puts
// its values over the defaults and marks the fields it set, and the project saved from the
// window records the preset's name with only what differs from it, which opening restores.
#include <QComboBox>
#include <QTemporaryDir>
#include <QTest>
#include <fstream>

#include "gui_test_classes.h"
#include "model/cloud.h"
#include "pipeline/project.h"
#include "run/run_spec.h"
#include "test_pipeline.h"
#include "workbench/main_window.h"
#include "workbench/param_editors.h"
#include "workbench/param_panel.h"
#include "workbench/pipeline_dock.h"
#include "workbench/project_controller.h"

namespace agrimap::gui_test {

using workbench::MainWindow;

class PresetTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    std::ofstream(dir_.filePath("exact.json").toStdString())
        << R"({"agrimap_preset": 1, "name": "exact", "pipeline": "gui_test",
              "description": "the exact mode, seven copies", "parameters":
              {"mode": "exact", "b": 7}})";
    add_test_plugin(registry_);
    QCOMPARE(registry_.load_presets(dir_.path().toStdString(), true), std::size_t{1});
  }

  void choosing_a_preset_sets_and_marks_its_fields() {
    MainWindow window(registry_);
    window.set_error_dialogs(false);
    workbench::PipelineDock* dock = window.pipeline_dock();
    QVERIFY(dock->select_pipeline("gui_test"));
    auto* combo = dock->findChild<QComboBox*>("preset");
    QVERIFY(combo);
    QCOMPARE(combo->count(), 2);  // no preset, exact
    QVERIFY(combo->itemText(1).startsWith("exact"));
    QVERIFY(!dock->panel()->marked("b"));

    QVERIFY(dock->select_preset("exact"));
    QCOMPARE(std::get<std::string>(dock->values().at("mode")), std::string("exact"));
    QCOMPARE(std::get<std::int64_t>(dock->values().at("b")), std::int64_t{7});
    QCOMPARE(std::get<std::int64_t>(dock->values().at("a")), std::int64_t{2});  // default
    QVERIFY(dock->panel()->marked("mode"));
    QVERIFY(dock->panel()->marked("b"));
    QVERIFY(!dock->panel()->marked("a"));
    QVERIFY(!dock->select_preset("nope"));

    // A panel rebuilt while the window is visible (another pipeline chosen) shows its rows.
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    dock->panel()->build(registry_.find_pipeline("gui_test").get());
    QVERIFY(dock->panel()->editor("a")->isVisible());
    dock->panel()->set_values(dock->values());
    dock->panel()->mark_preset({"mode", "b"}, "exact");

    // An edit over the preset: the project records the name and only that edit.
    QVERIFY(dock->apply_overrides({"a=3"}).empty());
    const pipeline::Project p = run::to_project(window.projects()->current(), "");
    QCOMPARE(QString::fromStdString(p.preset), QString("exact"));
    QCOMPARE(p.parameters.size(), std::size_t{1});
    QCOMPARE(std::get<std::int64_t>(p.parameters.at("a")), std::int64_t{3});

    QVERIFY(dock->select_preset(""));  // back to no preset: the defaults, no marks
    QCOMPARE(std::get<std::int64_t>(dock->values().at("b")), std::int64_t{5});
    QVERIFY(!dock->panel()->marked("b"));
  }

  void opening_a_project_restores_its_preset() {
    const std::string cloud = dir_.filePath("cloud.pcd").toStdString();
    {
      std::ofstream out(cloud);
      out << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
             "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0 0 0\n1 1 1\n";
    }
    const QString project = dir_.filePath("p.agrimap.json");
    std::ofstream(project.toStdString())
        << R"({"agrimap_project": 1, "inputs": [{"path": "cloud.pcd"}],
              "pipeline": {"id": "gui_test"}, "preset": "exact", "parameters": {"a": 4}})";
    MainWindow window(registry_);
    window.set_error_dialogs(false);
    const Status s = window.projects()->open(project);
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().c_str());
    workbench::PipelineDock* dock = window.pipeline_dock();
    QCOMPARE(dock->preset() ? QString::fromStdString(dock->preset()->name) : QString(),
             QString("exact"));
    QCOMPARE(std::get<std::int64_t>(dock->values().at("a")), std::int64_t{4});
    QCOMPARE(std::get<std::int64_t>(dock->values().at("b")), std::int64_t{7});
    QVERIFY(dock->panel()->marked("b"));
  }

 private:
  QTemporaryDir dir_;
  pipeline::PluginRegistry registry_;
};

std::unique_ptr<QObject> make_preset_test() { return std::make_unique<PresetTest>(); }

}  // namespace agrimap::gui_test

#include "preset_test.moc"
