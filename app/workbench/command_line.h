// The workbench's command line:
//   agrimap [FILE] [--project FILE.json] [--open FILE] [--pipeline ID] [--preset NAME]
//           [--set key=value ...] [--run]
//   [--screenshot PNG] [--frame N] [--tab 3d|map]
//           [--lang en|zh_CN|de]
// A bare FILE is a project when it ends in .agrimap.json (the desktop entry passes it), else
// --open.
#pragma once

#include <QStringList>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap::workbench {

struct CommandLine {
  QString project;                // project file: its input, pipeline and parameters
  QString open;                   // file to open at start
  QString pipeline;               // pipeline id to select
  QString preset;                 // a preset of the pipeline, applied before the sets
  std::vector<std::string> sets;  // key=value parameter overrides, in order
  bool run = false;               // run the pipeline to the end after opening
  QString screenshot;             // save a PNG of the window and exit
  int frame = -1;                 // before the screenshot, the timeline cursor to frame N
  QString tab = "3d";             // the view shown in the screenshot: "3d" or "map"
  QString lang;                   // "" = system locale
};

// Languages with a translation; "en" is the source language.
QStringList supported_languages();

// True when the arguments ask only for --help or --version: answered without a display.
bool asks_help_or_version(int argc, char** argv);

// Parses QCoreApplication::arguments(). --help and --version print and exit(0) as usual;
// everything else that is wrong is an Error with a one-line message.
Expected<CommandLine> parse_command_line(const QStringList& arguments);

}  // namespace agrimap::workbench
