// The Pipeline dock's parameter panel, generated from PipelineDef::params: a labelled editor
// per parameter, its help as tooltip, and validation messages in red beside the field.
#pragma once

#include <QWidget>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"

class QFormLayout;
class QLabel;

namespace agrimap::workbench {

class ParamEditor;

class ParamPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParamPanel(QWidget* parent = nullptr);
  // Rebuilds the editors for `def` (nullptr: no pipeline), showing its defaults.
  void build(const pipeline::PipelineDef* def);
  void set_values(const pipeline::ParamValues& values);
  // Clears the message of `edited_key`, then shows each issue beside its field (issues of
  // keys without a field go to the panel's header line).
  void show_issues(const std::string& edited_key, const std::vector<pipeline::Issue>& issues);
  void clear_issues();
  // Marks the fields a preset set (bold label, the preset named in the tooltip); an empty
  // set clears the marks.
  void mark_preset(const std::set<std::string>& keys, const QString& preset);
  bool marked(const std::string& key) const;  // tests
  std::size_t field_count() const { return rows_.size(); }
  QString message(const std::string& key) const;  // the red text beside `key` (tests)
  ParamEditor* editor(const std::string& key) const;

 signals:
  void edited(const std::string& key, const pipeline::ParamValue& value);

 private:
  struct Row {
    ParamEditor* editor = nullptr;
    QLabel* message = nullptr;
    QLabel* label = nullptr;
    QString tooltip;
    bool marked = false;
  };
  QFormLayout* form_;
  QLabel* header_;  // issues that belong to no single field
  std::map<std::string, Row> rows_;
};

}  // namespace agrimap::workbench
