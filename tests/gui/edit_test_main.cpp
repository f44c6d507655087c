// The editing GUI tests (edit_test.cpp) in their own QApplication and process, so that they
// run beside gui_workbench_test and its real plugins stay out of that binary.
#include <QApplication>
#include <QTest>
#include <memory>

#include "gui_test_util.h"
#include "render/vtk_view.h"

namespace agrimap::gui_test {
std::unique_ptr<QObject> make_edit_test();
}

int main(int argc, char** argv) {
  agrimap::render::set_default_surface_format();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("agrimap-gui-test");  // keeps the user's QSettings apart
  auto test = agrimap::gui_test::make_edit_test();
  return agrimap::gui_test::exit_code(QTest::qExec(test.get(), argc, argv), AGRIMAP_GUI_SKIP_CODE);
}
