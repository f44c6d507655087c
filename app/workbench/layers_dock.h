// The Layers dock: the view's layers as a checkable list (visibility), colouring of the
// selected cloud layer and a camera reset.
#pragma once

#include <QDockWidget>

class QComboBox;
class QListWidget;

namespace agrimap::render {
class VtkView;
}

namespace agrimap::workbench {

class LayersDock : public QDockWidget {
  Q_OBJECT

 public:
  LayersDock(render::VtkView& view, QWidget* parent = nullptr);
  QListWidget* list() const { return list_; }  // (tests)

 private:
  void refresh();  // from the view's layers
  void on_selection();

  render::VtkView& view_;
  QListWidget* list_;
  QComboBox* colour_;
};

}  // namespace agrimap::workbench
