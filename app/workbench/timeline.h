// The Dataset dock's timeline: a scrubber over the time span of the stream that drives the
// pipeline's frames. Moving it emits the cursor time and the frame at that time (the last
// frame stamped at or before it); while "Follow" is on, a run moves the cursor along.
#pragma once

#include <QWidget>
#include <vector>

class QCheckBox;
class QLabel;
class QSlider;

namespace agrimap::workbench {

class Timeline : public QWidget {
  Q_OBJECT

 public:
  explicit Timeline(QWidget* parent = nullptr);
  // The frames' stamps [s], ascending (empty: no timeline). The cursor goes to the start.
  void set_stamps(std::vector<double> stamps);
  bool has_span() const { return !stamps_.empty(); }
  double cursor() const { return cursor_; }  // [s]
  // [s] the first frame's stamp: times shown to the user are seconds since it (0 when empty)
  double start() const { return stamps_.empty() ? 0.0 : stamps_.front(); }
  int frame() const;  // at the cursor, -1 when none
  // Moves the cursor to `stamp` [s] (clamped to the span) and emits cursor_moved.
  void set_cursor(double stamp);
  // Moves the cursor to frame `index` (0-based, clamped) and emits cursor_moved.
  void set_frame(int index);
  // A frame ran: with "Follow" on, the cursor moves to it without emitting cursor_moved.
  void follow(double stamp);
  bool following() const;
  QSlider* slider() const { return slider_; }  // (tests)

 signals:
  void cursor_moved(double stamp, int frame);

 private:
  void on_slider(int value);
  void show_label();

  std::vector<double> stamps_;
  double cursor_ = 0.0;
  QSlider* slider_;
  QLabel* label_;
  QCheckBox* follow_;
};

}  // namespace agrimap::workbench
