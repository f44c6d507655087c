// One editor widget per parameter type, generated from a ParamSpec (the pipeline's table is
// the single declaration; nothing here knows a particular plugin's parameters).
#pragma once

#include <QWidget>

#include "pipeline/param.h"

namespace agrimap::workbench {

class ParamEditor : public QWidget {
  Q_OBJECT

 public:
  using QWidget::QWidget;
  virtual pipeline::ParamValue value() const = 0;
  // Shows `v` without emitting edited() (values coming back from the session).
  virtual void set_value(const pipeline::ParamValue& v) = 0;

 signals:
  void edited();  // the user changed the value (after Enter or focus-out for typed text)
};

// bool: QCheckBox; int: QSpinBox; double: QDoubleSpinBox with min/max and the unit as
// suffix; enum: QComboBox; string: QLineEdit; file: QLineEdit + browse; ROI: 6 spin boxes.
ParamEditor* make_param_editor(const pipeline::ParamSpec& spec, QWidget* parent);

// The ROI editor, separate because it is a grid of its own.
ParamEditor* make_roi_editor(const pipeline::ParamSpec& spec, QWidget* parent);

}  // namespace agrimap::workbench
