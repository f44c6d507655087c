#include "workbench/command_line.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace agrimap::workbench {

QStringList supported_languages() { return {"en", "zh_CN", "de"}; }

bool asks_help_or_version(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QString a = QString::fromLocal8Bit(argv[i]);
    if (a == "--help" || a == "-h" || a == "--help-all" || a == "--version" || a == "-v") {
      return true;
    }
  }
  return false;
}

Expected<CommandLine> parse_command_line(const QStringList& arguments) {
  QCommandLineParser p;
  p.setApplicationDescription(
      QCoreApplication::translate("CommandLine", "agrimap workbench: maps from robot recordings"));
  p.addHelpOption();
  p.addVersionOption();
  const QCommandLineOption project(
      "project",
      QCoreApplication::translate("CommandLine",
                                  "Open a project: its input, pipeline and "
                                  "parameters."),
      "FILE");
  const QCommandLineOption open("open", QCoreApplication::translate("CommandLine", "Open FILE."),
                                "FILE");
  const QCommandLineOption pipeline(
      "pipeline", QCoreApplication::translate("CommandLine", "Select pipeline ID."), "ID");
  const QCommandLineOption preset(
      "preset",
      QCoreApplication::translate("CommandLine", "Apply the pipeline's preset NAME before --set."),
      "NAME");
  const QCommandLineOption set(
      "set", QCoreApplication::translate("CommandLine", "Set a parameter (repeatable)."),
      "key=value");
  const QCommandLineOption run(
      "run", QCoreApplication::translate("CommandLine", "Run the pipeline to the end."));
  const QCommandLineOption screenshot(
      "screenshot",
      QCoreApplication::translate("CommandLine", "Save a screenshot of the window and exit."),
      "PNG");
  const QCommandLineOption frame(
      "frame",
      QCoreApplication::translate("CommandLine",
                                  "Before the screenshot, put the timeline cursor on frame N "
                                  "(from 1)."),
      "N");
  const QCommandLineOption tab(
      "tab",
      QCoreApplication::translate("CommandLine",
                                  "The view the screenshot shows: 3d (default) or map."),
      "NAME");
  const QCommandLineOption lang(
      "lang", QCoreApplication::translate("CommandLine", "Language: en, zh_CN or de."), "LANG");
  p.addOptions({project, open, pipeline, preset, set, run, screenshot, frame, tab, lang});
  p.process(arguments);  // exits on --help, --version

  CommandLine c;
  c.project = p.value(project);
  c.open = p.value(open);
  if (!c.project.isEmpty() && (!c.open.isEmpty() || p.isSet(pipeline))) {
    return Error{"--project names the input and pipeline: give no --open or --pipeline with it"};
  }
  c.pipeline = p.value(pipeline);
  c.preset = p.value(preset);
  for (const QString& s : p.values(set)) {
    if (!s.contains('=')) return Error{"--set expects key=value, got '" + s.toStdString() + "'"};
    c.sets.push_back(s.toStdString());
  }
  c.run = p.isSet(run);
  c.screenshot = p.value(screenshot);
  if (p.isSet(frame)) {
    bool ok = false;
    c.frame = p.value(frame).toInt(&ok) - 1;
    if (!ok || c.frame < 0) {
      return Error{"--frame expects a frame number from 1, got '" + p.value(frame).toStdString() +
                   "'"};
    }
  }
  if (p.isSet(tab)) {
    c.tab = p.value(tab);
    if (c.tab != "3d" && c.tab != "map") {
      return Error{"--tab: unknown view '" + c.tab.toStdString() + "' (use 3d or map)"};
    }
  }
  c.lang = p.value(lang);
  if (!c.lang.isEmpty() && !supported_languages().contains(c.lang)) {
    return Error{"--lang: unknown language '" + c.lang.toStdString() + "' (use en, zh_CN or de)"};
  }
  // One bare FILE (what the desktop entry passes on a double-click): a *.agrimap.json is a
  // project, anything else is opened.
  const QStringList bare = p.positionalArguments();
  if (bare.size() > 1 || (bare.size() == 1 && (!c.project.isEmpty() || !c.open.isEmpty()))) {
    return Error{"unexpected argument '" + bare.back().toStdString() + "' (use --open FILE)"};
  }
  if (bare.size() == 1 && bare.front().endsWith(".agrimap.json")) {
    if (p.isSet(pipeline)) {
      return Error{"a project names the input and pipeline: give no --pipeline with it"};
    }
    c.project = bare.front();
  } else if (bare.size() == 1) {
    c.open = bare.front();
  }
  if (c.run && c.open.isEmpty() && c.project.isEmpty()) {
    return Error{"--run needs --open FILE or --project FILE"};
  }
  return c;
}

}  // namespace agrimap::workbench
