// The Layers dock: the view's layers as a checkable list (visibility), colouring of the
// selected cloud layer (height, intensity, scan time, submap, solid), the ROI box's drag
// mode and a camera reset.
#pragma once

#include <QDockWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;

namespace agrimap::render {
class VtkView;
}

namespace agrimap::workbench {

class LayersDock : public QDockWidget {
  Q_OBJECT

 public:
  LayersDock(render::VtkView& view, QWidget* parent = nullptr);
  QListWidget* list() const { return list_; }        // (tests)
  QComboBox* colour_box() const { return colour_; }  // (tests)
  QString colour_label() const;                      // (tests)
  QCheckBox* roi_editing_box() const { return roi_edit_; }

 signals:
  void roi_editing_toggled(bool on);

 private:
  void refresh();  // from the view's layers
  void on_selection();

  render::VtkView& view_;
  QListWidget* list_;
  QComboBox* colour_;
  QLabel* colour_label_;  // "Colour <layer> by"
  QCheckBox* roi_edit_;
};

}  // namespace agrimap::workbench
