// The main window every workbench GUI test starts from: error dialogs off (they would block
// the test), 1400 x 900 (the size the screenshots in the user guide have), shown.
#pragma once

#include <QTest>
#include <memory>

#include "workbench/main_window.h"

namespace agrimap::gui_test {

inline std::unique_ptr<workbench::MainWindow> make_window(
    const pipeline::PluginRegistry& registry) {
  auto window = std::make_unique<workbench::MainWindow>(registry);
  window->set_error_dialogs(false);
  window->resize(1400, 900);
  window->show();
  return window;
}

// The built plugins and such a window, exposed: what a test class's initTestCase() sets up
// (`QVERIFY(fixture.start())`) and its cleanupTestCase() ends (`fixture.window.reset()`).
struct WindowFixture {
  pipeline::PluginRegistry registry;
  std::unique_ptr<workbench::MainWindow> window;
  bool start() {
    registry.load_directory(AGRIMAP_PLUGIN_DIR);
    window = make_window(registry);
    return QTest::qWaitForWindowExposed(window.get());
  }
};

}  // namespace agrimap::gui_test
