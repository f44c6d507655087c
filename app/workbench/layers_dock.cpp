#include "workbench/layers_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include "render/vtk_view.h"

namespace agrimap::workbench {

using render::ColorMode;

LayersDock::LayersDock(render::VtkView& view, QWidget* parent)
    : QDockWidget(tr("Layers"), parent), view_(view) {
  setObjectName("layers_dock");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  list_ = new QListWidget;
  colour_ = new QComboBox;
  colour_->addItem(tr("Height"), static_cast<int>(ColorMode::kHeight));
  colour_->addItem(tr("Intensity"), static_cast<int>(ColorMode::kIntensity));
  colour_->addItem(tr("Scan time"), static_cast<int>(ColorMode::kScanTime));
  colour_->addItem(tr("Submap"), static_cast<int>(ColorMode::kSubmap));
  colour_->addItem(tr("Solid"), static_cast<int>(ColorMode::kSolid));
  colour_->addItem(tr("RGB"), static_cast<int>(ColorMode::kRgb));
  colour_->addItem(tr("Class"), static_cast<int>(ColorMode::kClass));
  colour_->setItemData(6,
                       tr("The point's class (LAS classification in ASPRS colours: ground brown, "
                          "vegetation green, ...; a recording's label field)"),
                       Qt::ToolTipRole);
  colour_->setItemData(5, tr("The colour each point was recorded with (LAS, PCD or PLY colours)"),
                       Qt::ToolTipRole);
  colour_->setItemData(2, tr("Per-point time; in the map cloud, the time of the point's scan"),
                       Qt::ToolTipRole);
  colour_->setItemData(3, tr("In the map cloud, the submap of the point's scan; else the ring"),
                       Qt::ToolTipRole);
  colour_->setEnabled(false);
  auto* form = new QFormLayout;
  colour_label_ = new QLabel(tr("Colour by"));
  colour_label_->setObjectName("colour_label");
  form->addRow(colour_label_, colour_);
  roi_edit_ = new QCheckBox(tr("Drag the ROI box faces"));
  roi_edit_->setObjectName("roi_editing");
  roi_edit_->setToolTip(
      tr("Show handles on the ROI box; dragging a face changes the ROI parameter and re-runs"));
  auto* reset = new QPushButton(tr("Reset camera"));
  layout->addWidget(list_, 1);
  layout->addLayout(form);
  layout->addWidget(roi_edit_);
  layout->addWidget(reset);
  setWidget(body);

  connect(&view_, &render::VtkView::layers_changed, this, &LayersDock::refresh);
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    view_.set_layer_visible(item->data(Qt::UserRole).toString().toStdString(),
                            item->checkState() == Qt::Checked);
  });
  connect(list_, &QListWidget::currentItemChanged, this, &LayersDock::on_selection);
  connect(colour_, &QComboBox::activated, this, [this] {
    if (QListWidgetItem* item = list_->currentItem()) {
      const std::string id = item->data(Qt::UserRole).toString().toStdString();
      view_.set_layer_color_mode(id, static_cast<ColorMode>(colour_->currentData().toInt()));
      view_.set_legend_layer(id);  // the legend explains the colours just chosen
    }
  });
  connect(roi_edit_, &QCheckBox::toggled, this, &LayersDock::roi_editing_toggled);
  connect(reset, &QPushButton::clicked, &view_, &render::VtkView::reset_camera);
  refresh();
}

void LayersDock::refresh() {
  const QString current = list_->currentItem() ? list_->currentItem()->text() : QString();
  QSignalBlocker block(list_);
  list_->clear();
  for (const auto& id : view_.layer_ids()) {
    auto* item = new QListWidgetItem(QString::fromStdString(id), list_);
    item->setData(Qt::UserRole, QString::fromStdString(id));
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
    item->setCheckState(view_.layer_visible(id) ? Qt::Checked : Qt::Unchecked);
    if (item->text() == current) list_->setCurrentItem(item);
  }
  // Keep a layer selected so that "Colour by" always applies to something the user sees: a
  // hidden one (after a run the input is hidden under the map) gives way to the first visible
  // layer that can be coloured.
  QListWidgetItem* now = list_->currentItem();
  if (!now || now->checkState() != Qt::Checked) {
    for (int i = 0; i < list_->count(); ++i) {
      QListWidgetItem* item = list_->item(i);
      const std::string id = item->data(Qt::UserRole).toString().toStdString();
      if (item->checkState() == Qt::Checked && view_.layer_color_mode(id)) {
        list_->setCurrentItem(item);
        break;
      }
    }
  }
  if (!list_->currentItem() && list_->count() > 0) list_->setCurrentRow(0);
  on_selection();
}

QString LayersDock::colour_label() const { return colour_label_->text(); }

void LayersDock::on_selection() {
  QListWidgetItem* item = list_->currentItem();
  const auto mode = item ? view_.layer_color_mode(item->data(Qt::UserRole).toString().toStdString())
                         : std::nullopt;
  colour_->setEnabled(mode.has_value());
  // Which layer the choice colours, by name.
  colour_label_->setText(item ? tr("Colour %1 by").arg(item->text()) : tr("Colour by"));
  // RGB only for a cloud that has recorded colours.
  const bool rgb = item && view_.layer_has_rgb(item->data(Qt::UserRole).toString().toStdString());
  const bool classes =
      item && view_.layer_has_classes(item->data(Qt::UserRole).toString().toStdString());
  if (auto* model = qobject_cast<QStandardItemModel*>(colour_->model())) {
    model->item(colour_->findData(static_cast<int>(ColorMode::kRgb)))->setEnabled(rgb);
    model->item(colour_->findData(static_cast<int>(ColorMode::kClass)))->setEnabled(classes);
  }
  if (mode) colour_->setCurrentIndex(colour_->findData(static_cast<int>(*mode)));
}

}  // namespace agrimap::workbench
