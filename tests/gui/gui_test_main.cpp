// Runs every GUI test class in one QApplication (one OpenGL setup, one X connection).
#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>
#include <memory>
#include <vector>

#include "gui_test_classes.h"

int main(int argc, char** argv) {
  // The same GL setup as the workbench's main(): before QApplication.
  QSurfaceFormat f;
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setSamples(0);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setAlphaBufferSize(8);
  QSurfaceFormat::setDefaultFormat(f);
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);

  int failed = 0;
  std::vector<std::unique_ptr<QObject>> tests;
  tests.push_back(agrimap::gui_test::make_view_test());
  tests.push_back(agrimap::gui_test::make_workbench_test());
  for (auto& t : tests) failed += QTest::qExec(t.get(), argc, argv);
  return failed == 0 ? 0 : 1;
}
