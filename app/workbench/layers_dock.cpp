#include "workbench/layers_dock.h"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <QToolButton>
#include <QVBoxLayout>

#include "render/vtk_view.h"

namespace agrimap::workbench {

using render::ColorMode;

namespace {

constexpr int kFieldRole = Qt::UserRole + 1;  // the field name of a kField entry
constexpr int kFixedModes = 7;                // Height ... Class; fields follow

}  // namespace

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
  // "Colour map_cloud by" on a line of its own: beside the list it was cut to "Colour map_clo".
  form->addRow(colour_label_);
  form->addRow(colour_);
  classes_ = new QToolButton;
  classes_->setObjectName("class_filter");
  classes_->setPopupMode(QToolButton::InstantPopup);
  classes_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  classes_->setToolTip(tr("Show or hide the points of each class of the selected layer"));
  class_menu_ = new QMenu(classes_);
  classes_->setMenu(class_menu_);
  form->addRow(tr("Classes"), classes_);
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
    const std::string id = current_id();
    if (id.empty()) return;
    const auto mode = static_cast<ColorMode>(colour_->currentData().toInt());
    if (mode == ColorMode::kField) {
      view_.set_layer_color_field(id, colour_->currentData(kFieldRole).toString().toStdString());
    } else {
      view_.set_layer_color_mode(id, mode);
    }
    view_.set_legend_layer(id);  // the legend explains the colours just chosen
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
  const std::string id = current_id();
  fill_fields(id);
  fill_classes(id);
  const std::string field = view_.layer_color_field(id);  // "" unless coloured by a field
  if (!field.empty()) {
    colour_->setCurrentIndex(colour_->findData(QString::fromStdString(field), kFieldRole));
  } else if (mode.has_value()) {
    colour_->setCurrentIndex(colour_->findData(static_cast<int>(mode.value())));
  }
}

std::string LayersDock::current_id() const {
  QListWidgetItem* item = list_->currentItem();
  return item ? item->data(Qt::UserRole).toString().toStdString() : std::string();
}

void LayersDock::fill_fields(const std::string& id) {
  while (colour_->count() > kFixedModes) colour_->removeItem(colour_->count() - 1);
  const std::vector<std::string> fields = view_.layer_fields(id);
  if (fields.empty()) return;
  colour_->insertSeparator(colour_->count());
  for (const std::string& name : fields) {
    const QString field = QString::fromStdString(name);
    colour_->addItem(field, static_cast<int>(ColorMode::kField));
    colour_->setItemData(colour_->count() - 1, field, kFieldRole);
    colour_->setItemData(colour_->count() - 1,
                         tr("The per-point field '%1' of the source (a LAS record field or extra "
                            "bytes, a plant id or label)")
                             .arg(field),
                         Qt::ToolTipRole);
  }
}

void LayersDock::fill_classes(const std::string& id) {
  class_menu_->clear();
  const auto counts = view_.layer_class_counts(id);
  classes_->setEnabled(!counts.empty());
  if (counts.empty()) {
    classes_->setText(tr("none"));
    return;
  }
  const std::vector<std::uint8_t> hidden = view_.layer_hidden_classes(id);
  // The handlers only read the menu's check marks: rebuilding the menu inside an action's
  // signal would delete the action that is emitting.
  auto apply = [this, id] {
    std::vector<std::uint8_t> off;
    int shown = 0, all = 0;
    for (QAction* a : class_menu_->actions()) {
      if (!a->isCheckable()) continue;
      ++all;
      if (a->isChecked()) {
        ++shown;
      } else {
        off.push_back(static_cast<std::uint8_t>(a->data().toInt()));
      }
    }
    view_.set_layer_hidden_classes(id, off);
    classes_->setText(shown == all ? tr("all %1 shown").arg(all)
                                   : tr("%1 of %2 shown").arg(shown).arg(all));
  };
  QAction* all = class_menu_->addAction(tr("Show all"));
  connect(all, &QAction::triggered, this, [this, apply] {
    for (QAction* a : class_menu_->actions()) {
      if (a->isCheckable()) a->setChecked(true);
    }
    apply();
  });
  class_menu_->addSeparator();
  for (const auto& [code, n] : counts) {
    const char* name = render::asprs_class_name(code);
    const QString label =
        name ? QCoreApplication::translate("agrimap::render::VtkView", name) : tr("class");
    QAction* a = class_menu_->addAction(tr("%1 %2 (%3 points)").arg(code).arg(label).arg(n));
    a->setCheckable(true);
    a->setData(code);
    a->setChecked(std::find(hidden.begin(), hidden.end(), code) == hidden.end());
    connect(a, &QAction::triggered, this, apply);
  }
  const auto shown = std::count_if(counts.begin(), counts.end(), [&hidden](const auto& c) {
    return std::find(hidden.begin(), hidden.end(), c.first) == hidden.end();
  });
  classes_->setText(shown == static_cast<long>(counts.size())
                        ? tr("all %1 shown").arg(counts.size())
                        : tr("%1 of %2 shown").arg(shown).arg(counts.size()));
}

}  // namespace agrimap::workbench
