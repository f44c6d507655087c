// Runs every GUI test class in one QApplication (one OpenGL setup, one X connection).
#include <QApplication>
#include <QTest>
#include <memory>
#include <vector>

#include "gui_test_classes.h"
#include "gui_test_util.h"
#include "render/vtk_view.h"

int main(int argc, char** argv) {
  agrimap::render::set_default_surface_format();  // as the workbench does
  QApplication app(argc, argv);

  int failed = 0;
  std::vector<std::unique_ptr<QObject>> tests;
  tests.push_back(agrimap::gui_test::make_view_test());
  tests.push_back(agrimap::gui_test::make_workbench_test());
  tests.push_back(agrimap::gui_test::make_viewing_test());
  tests.push_back(agrimap::gui_test::make_preset_test());
  tests.push_back(agrimap::gui_test::make_inspector_images_test());
  tests.push_back(agrimap::gui_test::make_first_contact_test());
  tests.push_back(agrimap::gui_test::make_view_basics_test());
  tests.push_back(agrimap::gui_test::make_attributes_test());
  for (auto& t : tests) failed += QTest::qExec(t.get(), argc, argv);
  return agrimap::gui_test::exit_code(failed, AGRIMAP_GUI_SKIP_CODE);
}
