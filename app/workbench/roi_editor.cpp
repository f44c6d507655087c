// The ROI parameter editor: the box as six spin boxes [m]. Range limits and the frame are
// kept from the current value (they are edited through the CLI or the project file).
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <array>

#include "workbench/param_editors.h"

namespace agrimap::workbench {
namespace {

class RoiEditor : public ParamEditor {
  Q_OBJECT  // for tr()

      public : explicit RoiEditor(QWidget* parent)
      : ParamEditor(parent) {
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(4);
    const std::array<QString, 3> axes{"x", "y", "z"};
    grid->addWidget(new QLabel(tr("min")), 1, 0);
    grid->addWidget(new QLabel(tr("max")), 2, 0);
    for (int i = 0; i < 6; ++i) {
      auto* box = new QDoubleSpinBox;
      box->setMinimumWidth(56);  // [px]: three abreast must fit the dock
      box->setRange(-1e5, 1e5);  // [m]
      box->setDecimals(2);
      box->setSingleStep(0.5);
      box->setKeyboardTracking(false);
      box->setToolTip(tr("%1 %2 [m]").arg(i < 3 ? tr("min") : tr("max"), axes[i % 3]));
      grid->addWidget(box, 1 + i / 3, 1 + i % 3);
      connect(box, &QDoubleSpinBox::valueChanged, this, &ParamEditor::edited);
      boxes_[static_cast<std::size_t>(i)] = box;
    }
    for (int a = 0; a < 3; ++a) {
      // The unit sits in the header: a " m" suffix in each box would not fit the dock.
      grid->addWidget(new QLabel(axes[static_cast<std::size_t>(a)] + " [m]"), 0, 1 + a,
                      Qt::AlignHCenter);
    }
  }

  pipeline::ParamValue value() const override {
    Roi r = current_;
    double* fields[6] = {&r.min_x, &r.min_y, &r.min_z, &r.max_x, &r.max_y, &r.max_z};
    for (std::size_t i = 0; i < 6; ++i) *fields[i] = boxes_[i]->value();
    return r;
  }

  void set_value(const pipeline::ParamValue& v) override {
    if (const Roi* r = std::get_if<Roi>(&v)) current_ = *r;
    const double fields[6] = {current_.min_x, current_.min_y, current_.min_z,
                              current_.max_x, current_.max_y, current_.max_z};
    for (std::size_t i = 0; i < 6; ++i) {
      QSignalBlocker block(boxes_[i]);
      boxes_[i]->setValue(fields[i]);
    }
  }

 private:
  std::array<QDoubleSpinBox*, 6> boxes_{};
  Roi current_;
};

}  // namespace

ParamEditor* make_roi_editor(const pipeline::ParamSpec&, QWidget* parent) {
  return new RoiEditor(parent);
}

}  // namespace agrimap::workbench

#include "roi_editor.moc"
