#include "render/vtk_event_bridge.h"

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>
#include <string>

namespace agrimap::render {
namespace {

// X11 key symbol names that VTK's styles compare against; printable keys use their text.
std::string keysym(const QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_Return:
      return "Return";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Shift:
      return "Shift_L";
    case Qt::Key_Control:
      return "Control_L";
    case Qt::Key_Alt:
      return "Alt_L";
    default:
      break;
  }
  const QString text = e->text();
  return text.isEmpty() ? std::string() : text.toStdString();
}

unsigned long button_event(Qt::MouseButton b, bool press) {
  switch (b) {
    case Qt::LeftButton:
      return press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

}  // namespace

void VtkEventBridge::set_position(double x, double y, double dpr, int height_px) {
  const int px = static_cast<int>(std::lround(x * dpr));
  const int py = height_px - 1 - static_cast<int>(std::lround(y * dpr));
  interactor_->SetEventPosition(px, py);
}

bool VtkEventBridge::forward(QEvent* event, double dpr, int height_px) {
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      const Qt::KeyboardModifiers m = e->modifiers();
      interactor_->SetControlKey(m.testFlag(Qt::ControlModifier));
      interactor_->SetShiftKey(m.testFlag(Qt::ShiftModifier));
      interactor_->SetAltKey(m.testFlag(Qt::AltModifier));
      interactor_->SetRepeatCount(event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
      set_position(e->position().x(), e->position().y(), dpr, height_px);
      unsigned long id = vtkCommand::MouseMoveEvent;
      if (event->type() != QEvent::MouseMove) {
        id = button_event(e->button(), event->type() != QEvent::MouseButtonRelease);
      }
      if (id == vtkCommand::NoEvent) return false;
      interactor_->InvokeEvent(id, e);
      return true;
    }
    case QEvent::Wheel: {
      auto* e = static_cast<QWheelEvent*>(event);
      set_position(e->position().x(), e->position().y(), dpr, height_px);
      const int dy = e->angleDelta().y();
      if (dy == 0) return false;
      interactor_->InvokeEvent(
          dy > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, e);
      return true;
    }
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
      auto* e = static_cast<QKeyEvent*>(event);
      // Tab moves the keyboard focus between widgets; VTK has no use for it.
      if (e->key() == Qt::Key_Tab || e->key() == Qt::Key_Backtab) return false;
      const std::string sym = keysym(e);
      const char code = e->text().isEmpty() ? '\0' : e->text().at(0).toLatin1();
      // 'e' and 'q' would ask the interactor to quit and '3' toggles stereo rendering, which
      // a QOpenGLWidget context cannot do: keep them from VTK.
      if (code == 'e' || code == 'q' || code == 'E' || code == 'Q' || code == '3') return false;
      const Qt::KeyboardModifiers m = e->modifiers();
      interactor_->SetKeyEventInformation(m.testFlag(Qt::ControlModifier),
                                          m.testFlag(Qt::ShiftModifier), code,
                                          e->isAutoRepeat() ? 1 : 0, sym.c_str());
      interactor_->SetAltKey(m.testFlag(Qt::AltModifier));
      if (event->type() == QEvent::KeyPress) {
        interactor_->InvokeEvent(vtkCommand::KeyPressEvent, e);
        if (code != '\0') interactor_->InvokeEvent(vtkCommand::CharEvent, e);
      } else {
        interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, e);
      }
      return true;
    }
    case QEvent::Enter:
      interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
      return true;
    case QEvent::Leave:
      interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
      return true;
    default:
      return false;
  }
}

}  // namespace agrimap::render
