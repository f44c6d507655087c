// Settings: the interface language (English, Simplified Chinese, German or the system's),
// stored in QSettings under "language" and used at the next start unless --lang is given.
#pragma once

#include <QDialog>
#include <QString>

class QComboBox;

namespace agrimap::workbench {

// The saved language code ("" = the system's).
QString saved_language();

class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SettingsDialog(QWidget* parent = nullptr);
  QString language() const;  // the chosen code, "" = system
  void set_language(const QString& code);
  void save() const;  // writes the choice to QSettings

 private:
  QComboBox* language_;
};

}  // namespace agrimap::workbench
