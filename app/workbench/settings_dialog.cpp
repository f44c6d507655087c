#include "workbench/settings_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QVBoxLayout>

#include "workbench/command_line.h"

namespace agrimap::workbench {

namespace {
const char* kLanguageKey = "language";
}  // namespace

QString saved_language() {
  const QString code = QSettings().value(kLanguageKey).toString();
  return supported_languages().contains(code) ? code : QString();
}

SettingsDialog::SettingsDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Settings"));
  setObjectName("settings_dialog");
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  language_ = new QComboBox;
  language_->addItem(tr("System language"), QString());
  // Each language in its own name, so that it can be found whatever the current one is.
  language_->addItem("English", "en");
  language_->addItem(QString::fromUtf8("简体中文"), "zh_CN");
  language_->addItem("Deutsch", "de");
  form->addRow(tr("Language:"), language_);
  layout->addLayout(form);
  auto* note = new QLabel(tr("The language changes the next time agrimap starts."));
  note->setWordWrap(true);
  layout->addWidget(note);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    save();
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  set_language(saved_language());
}

QString SettingsDialog::language() const { return language_->currentData().toString(); }

void SettingsDialog::set_language(const QString& code) {
  const int i = language_->findData(code);
  language_->setCurrentIndex(i < 0 ? 0 : i);
}

void SettingsDialog::save() const { QSettings().setValue(kLanguageKey, language()); }

}  // namespace agrimap::workbench
