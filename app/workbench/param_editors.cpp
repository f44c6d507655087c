#include "workbench/param_editors.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <cmath>
#include <limits>

namespace agrimap::workbench {
namespace {

using pipeline::ParamSpec;
using pipeline::ParamValue;

// Spin boxes need finite bounds; an unbounded parameter gets a range no real value reaches.
constexpr double kUnbounded = 1e9;

QString suffix(const ParamSpec& spec) {
  return spec.unit.empty() ? QString() : " " + QString::fromStdString(spec.unit);
}

template <class T>
T get_or(const ParamValue& v, T fallback) {
  const T* p = std::get_if<T>(&v);
  return p ? *p : fallback;
}

// Spin boxes ask for the width of their widest possible value; allow them to be narrower so
// the panel fits the dock.
template <class Box>
Box* narrow(Box* box) {
  box->setMinimumWidth(72);  // [px]
  return box;
}

QHBoxLayout* bare_layout(QWidget* w) {
  auto* l = new QHBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  return l;
}

class BoolEditor : public ParamEditor {
 public:
  explicit BoolEditor(QWidget* parent) : ParamEditor(parent), box_(new QCheckBox(this)) {
    bare_layout(this)->addWidget(box_);
    connect(box_, &QCheckBox::toggled, this, &ParamEditor::edited);
  }
  ParamValue value() const override { return box_->isChecked(); }
  void set_value(const ParamValue& v) override {
    QSignalBlocker block(box_);
    box_->setChecked(get_or(v, false));
  }

 private:
  QCheckBox* box_;
};

class IntEditor : public ParamEditor {
 public:
  IntEditor(const ParamSpec& spec, QWidget* parent)
      : ParamEditor(parent), box_(narrow(new QSpinBox)) {
    const double int_max = std::numeric_limits<int>::max();
    box_->setRange(static_cast<int>(std::max(-int_max, spec.min.value_or(-int_max))),
                   static_cast<int>(std::min(int_max, spec.max.value_or(int_max))));
    box_->setSuffix(suffix(spec));
    box_->setKeyboardTracking(false);  // one edit per Enter, not one per keystroke
    bare_layout(this)->addWidget(box_);
    connect(box_, &QSpinBox::valueChanged, this, &ParamEditor::edited);
  }
  ParamValue value() const override { return static_cast<std::int64_t>(box_->value()); }
  void set_value(const ParamValue& v) override {
    QSignalBlocker block(box_);
    box_->setValue(static_cast<int>(get_or<std::int64_t>(v, 0)));
  }

 private:
  QSpinBox* box_;
};

class DoubleEditor : public ParamEditor {
 public:
  DoubleEditor(const ParamSpec& spec, QWidget* parent)
      : ParamEditor(parent), box_(narrow(new QDoubleSpinBox)) {
    // Step and decimals follow the default's magnitude: 0.05 m steps by 0.005, 20 m by 5.
    const double d = std::fabs(get_or(spec.default_value, 1.0));
    const double step = d > 0 ? std::pow(10.0, std::floor(std::log10(d))) * 0.5 : 0.1;
    box_->setDecimals(std::clamp(1 - static_cast<int>(std::floor(std::log10(step))), 2, 8));
    box_->setSingleStep(step);
    box_->setRange(spec.min.value_or(-kUnbounded), spec.max.value_or(kUnbounded));
    box_->setSuffix(suffix(spec));
    box_->setKeyboardTracking(false);
    bare_layout(this)->addWidget(box_);
    connect(box_, &QDoubleSpinBox::valueChanged, this, &ParamEditor::edited);
  }
  ParamValue value() const override { return box_->value(); }
  void set_value(const ParamValue& v) override {
    QSignalBlocker block(box_);
    box_->setValue(get_or(v, 0.0));
  }

 private:
  QDoubleSpinBox* box_;
};

class EnumEditor : public ParamEditor {
 public:
  EnumEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(parent), box_(new QComboBox) {
    for (const auto& c : spec.choices) box_->addItem(QString::fromStdString(c));
    bare_layout(this)->addWidget(box_);
    connect(box_, &QComboBox::currentIndexChanged, this, &ParamEditor::edited);
  }
  ParamValue value() const override { return box_->currentText().toStdString(); }
  void set_value(const ParamValue& v) override {
    QSignalBlocker block(box_);
    box_->setCurrentText(QString::fromStdString(get_or<std::string>(v, {})));
  }

 private:
  QComboBox* box_;
};

// Strings and files; files get a browse button using the spec's filter ("*.pcd *.ply").
class TextEditor : public ParamEditor {
  Q_OBJECT  // for tr(): translations are looked up under this class's own name

      public : TextEditor(const ParamSpec& spec, QWidget* parent)
      : ParamEditor(parent), edit_(new QLineEdit) {
    auto* layout = bare_layout(this);
    layout->addWidget(edit_);
    connect(edit_, &QLineEdit::editingFinished, this, [this] {
      if (edit_->isModified()) emit edited();
      edit_->setModified(false);
    });
    if (spec.type != pipeline::ParamType::kFile) return;
    auto* browse = new QToolButton;
    browse->setText(tr("Browse…"));
    layout->addWidget(browse);
    const QString filter = QString::fromStdString(spec.file_filter);
    connect(browse, &QToolButton::clicked, this, [this, filter] {
      const QString path = QFileDialog::getOpenFileName(this, tr("Choose a file"), edit_->text(),
                                                        filter.isEmpty() ? QString() : filter);
      if (path.isEmpty()) return;
      edit_->setText(path);
      emit edited();
    });
  }
  ParamValue value() const override { return edit_->text().toStdString(); }
  void set_value(const ParamValue& v) override {
    QSignalBlocker block(edit_);
    edit_->setText(QString::fromStdString(get_or<std::string>(v, {})));
  }

 private:
  QLineEdit* edit_;
};

}  // namespace

ParamEditor* make_param_editor(const ParamSpec& spec, QWidget* parent) {
  ParamEditor* e = nullptr;
  switch (spec.type) {
    case pipeline::ParamType::kBool:
      e = new BoolEditor(parent);
      break;
    case pipeline::ParamType::kInt:
      e = new IntEditor(spec, parent);
      break;
    case pipeline::ParamType::kDouble:
      e = new DoubleEditor(spec, parent);
      break;
    case pipeline::ParamType::kEnum:
      e = new EnumEditor(spec, parent);
      break;
    case pipeline::ParamType::kString:
    case pipeline::ParamType::kFile:
      e = new TextEditor(spec, parent);
      break;
    case pipeline::ParamType::kRoi:
      e = make_roi_editor(spec, parent);
      break;
  }
  e->set_value(spec.default_value);
  return e;
}

}  // namespace agrimap::workbench

#include "param_editors.moc"
