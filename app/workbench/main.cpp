// agrimap: the Qt6 workbench. See command_line.h for the options.
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QTimer>
#include <QTranslator>
#include <cstdio>

#include "pipeline/registry.h"
#include "render/vtk_view.h"
#include "workbench/command_line.h"
#include "workbench/main_window.h"
#include "workbench/settings_dialog.h"
#include "workbench/startup_script.h"

namespace {

// Our strings from the .qm files beside the executable (<exe>/../share/agrimap/translations:
// build/ and /usr alike), Qt's own (dialog buttons) from Qt's folder.
void install_translations(QApplication& app, const QString& lang) {
  const QLocale locale = lang.isEmpty() ? QLocale::system() : QLocale(lang);
  QLocale::setDefault(locale);
  const QString ours_dir =
      QDir(QCoreApplication::applicationDirPath()).filePath("../share/agrimap/translations");
  auto* ours = new QTranslator(&app);
  if (ours->load(locale, "agrimap", "_", QDir::cleanPath(ours_dir))) {
    app.installTranslator(ours);
  } else if (locale.language() != QLocale::English && locale.language() != QLocale::C) {
    std::fprintf(stderr, "agrimap: warning: no %s translation in %s\n", qPrintable(locale.name()),
                 qPrintable(QDir::cleanPath(ours_dir)));
  }
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    app.installTranslator(qt);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (agrimap::workbench::asks_help_or_version(argc, argv)) {  // no display needed for these
    QCoreApplication core(argc, argv);
    QCoreApplication::setApplicationName("agrimap");
    QCoreApplication::setApplicationVersion(AGRIMAP_VERSION);
    auto cl = agrimap::workbench::parse_command_line(QCoreApplication::arguments());
    if (!cl.ok()) std::fprintf(stderr, "agrimap: error: %s\n", cl.error().c_str());
    return cl.ok() ? 0 : 2;
  }
  agrimap::render::set_default_surface_format();  // before QApplication
  QApplication app(argc, argv);
  QApplication::setApplicationName("agrimap");
  QApplication::setApplicationVersion(AGRIMAP_VERSION);
  QApplication::setOrganizationName("agrimap");  // QSettings: recent projects, language
  auto cl = agrimap::workbench::parse_command_line(QApplication::arguments());
  if (!cl.ok()) {
    std::fprintf(stderr, "agrimap: error: %s\n", cl.error().c_str());
    return 2;
  }
  install_translations(app, cl->lang.isEmpty() ? agrimap::workbench::saved_language() : cl->lang);

  agrimap::pipeline::PluginRegistry registry;  // outlives the window: it owns the pipelines
  registry.load_installed();
  agrimap::workbench::MainWindow window(registry);
  window.resize(1400, 900);
  const bool scripted = !cl->screenshot.isEmpty();
  window.set_error_dialogs(!scripted);
  window.show();

  agrimap::workbench::StartupScript script(window, *cl);
  QObject::connect(&script, &agrimap::workbench::StartupScript::finished, &app,
                   [](int code) { QApplication::exit(code); });
  QTimer::singleShot(0, &script, &agrimap::workbench::StartupScript::start);
  return QApplication::exec();
}
