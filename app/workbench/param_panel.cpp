#include "workbench/param_panel.h"
#include "workbench/plugin_text.h"

#include <QCoreApplication>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "workbench/param_editors.h"

namespace agrimap::workbench {
namespace {

QLabel* message_label() {
  auto* l = new QLabel;
  l->setStyleSheet("color: #d32f2f;");  // red: the value was refused
  l->setWordWrap(true);
  l->hide();
  return l;
}

QString tooltip(const pipeline::ParamSpec& spec) {
  QString tip = plugin_text(spec.help);
  if (!spec.unit.empty()) {
    tip += "\n" + ParamPanel::tr("Unit: %1").arg(QString::fromStdString(spec.unit));
  }
  if (spec.min || spec.max) {
    tip += "\n" + ParamPanel::tr("Range: %1 … %2")
                      .arg(spec.min ? QString::number(*spec.min) : QStringLiteral("-∞"),
                           spec.max ? QString::number(*spec.max) : QStringLiteral("∞"));
  }
  QStringList steps;
  for (const auto& a : spec.affects) steps << QString::fromStdString(a);
  if (!steps.isEmpty()) tip += "\n" + ParamPanel::tr("Steps: %1").arg(steps.join(", "));
  return tip;
}

}  // namespace

ParamPanel::ParamPanel(QWidget* parent) : QWidget(parent), form_(new QFormLayout) {
  header_ = message_label();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(header_);
  layout->addLayout(form_);
  layout->addStretch(1);
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
}

void ParamPanel::build(const pipeline::PipelineDef* def) {
  while (form_->rowCount() > 0) form_->removeRow(0);
  rows_.clear();
  header_->hide();
  if (!def) return;
  for (const auto& spec : def->params) {
    auto* field = new QWidget;
    auto* column = new QVBoxLayout(field);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    Row row;
    row.editor = make_param_editor(spec, field);
    row.message = message_label();
    column->addWidget(row.editor);
    column->addWidget(row.message);
    // Labels come from the plugin; a translation can be supplied under the "params" context.
    auto* label = new QLabel(plugin_text(spec.label));
    row.tooltip = tooltip(spec);
    label->setToolTip(row.tooltip);
    row.editor->setToolTip(row.tooltip);
    row.label = label;
    form_->addRow(label, field);
    // Shown now: a panel rebuilt while visible (another pipeline chosen) otherwise stayed
    // blank, its rows laid out but never painted (seen on cartographer2d_scan under Xvfb).
    label->show();
    field->show();
    const std::string key = spec.key;
    connect(row.editor, &ParamEditor::edited, this,
            [this, key, editor = row.editor] { emit edited(key, editor->value()); });
    rows_[key] = row;
  }
}

void ParamPanel::set_values(const pipeline::ParamValues& values) {
  for (auto& [key, row] : rows_) {
    if (auto it = values.find(key); it != values.end()) row.editor->set_value(it->second);
  }
}

void ParamPanel::show_issues(const std::string& edited_key,
                             const std::vector<pipeline::Issue>& issues) {
  if (auto it = rows_.find(edited_key); it != rows_.end()) it->second.message->hide();
  header_->hide();
  QStringList general;
  for (const auto& issue : issues) {
    const QString text = QString::fromStdString(issue.message);
    if (auto it = rows_.find(issue.key); it != rows_.end()) {
      it->second.message->setText(text);
      it->second.message->show();
    } else {
      general << QString::fromStdString(issue.key) + ": " + text;
    }
  }
  if (!general.isEmpty()) {
    header_->setText(general.join("\n"));
    header_->show();
  }
}

void ParamPanel::clear_issues() {
  for (auto& [key, row] : rows_) row.message->hide();
  header_->hide();
}

void ParamPanel::mark_preset(const std::set<std::string>& keys, const QString& preset) {
  for (auto& [key, row] : rows_) {
    row.marked = keys.count(key) > 0;
    QFont font = row.label->font();
    font.setBold(row.marked);
    row.label->setFont(font);
    const QString tip =
        row.marked ? row.tooltip + "\n" + tr("Set by the preset %1").arg(preset) : row.tooltip;
    row.label->setToolTip(tip);
    row.editor->setToolTip(tip);
  }
}

bool ParamPanel::marked(const std::string& key) const {
  auto it = rows_.find(key);
  return it != rows_.end() && it->second.marked;
}

QString ParamPanel::message(const std::string& key) const {
  auto it = rows_.find(key);
  return it == rows_.end() || it->second.message->isHidden() ? QString()
                                                             : it->second.message->text();
}

ParamEditor* ParamPanel::editor(const std::string& key) const {
  auto it = rows_.find(key);
  return it == rows_.end() ? nullptr : it->second.editor;
}

}  // namespace agrimap::workbench
