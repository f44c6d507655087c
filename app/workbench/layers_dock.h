// The Layers dock: the view's layers as a checkable list (visibility), colouring of the
// selected cloud layer (height, intensity, scan time, submap, solid, RGB, class, or any
// per-point field of its source), a filter by class, the ROI box's drag mode and a camera
// reset.
#pragma once

#include <QDockWidget>
#include <string>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QMenu;
class QToolButton;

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
  QToolButton* classes_button() const { return classes_; }  // (tests)

 signals:
  void roi_editing_toggled(bool on);

 private:
  void refresh();  // from the view's layers
  void on_selection();
  std::string current_id() const;            // the selected layer's id, "" for none
  void fill_fields(const std::string& id);   // the field entries of "Colour by"
  void fill_classes(const std::string& id);  // the class filter's menu

  render::VtkView& view_;
  QListWidget* list_;
  QComboBox* colour_;
  QLabel* colour_label_;  // "Colour <layer> by"
  QToolButton* classes_;  // class filter of the selected layer
  QMenu* class_menu_;
  QCheckBox* roi_edit_;
};

}  // namespace agrimap::workbench
