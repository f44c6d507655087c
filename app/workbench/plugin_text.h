// A plugin's own text (a pipeline's label or description, a parameter's label or help, a
// step's label, a preset's description) in the UI language. The plugins' tables hold the
// English source; scripts/plugin_strings.py copies them into translations/plugin_strings.cpp
// (context "plugins") so that they are translated in the same .ts files as the workbench.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <string>

namespace agrimap::workbench {

inline QString plugin_text(const std::string& english) {
  return english.empty() ? QString() : QCoreApplication::translate("plugins", english.c_str());
}

}  // namespace agrimap::workbench
