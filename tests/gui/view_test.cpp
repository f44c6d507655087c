// VtkView on its own: it draws the cloud, keeps the point budget while the camera moves and
// draws in full when it stops, and manages layers.
#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <algorithm>
#include <vector>

#include "gui_test_classes.h"
#include "gui_test_util.h"
#include "render/vtk_view.h"

namespace agrimap::gui_test {
namespace {

using render::ColorMode;
using render::VtkView;

void send_mouse(VtkView& view, QEvent::Type type, QPoint pos, Qt::MouseButtons buttons) {
  QMouseEvent e(type, QPointF(pos), QPointF(view.mapToGlobal(pos)),
                type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(&view, &e);
}

void send_wheel(VtkView& view, QPoint pos, int delta) {
  QWheelEvent e(QPointF(pos), QPointF(view.mapToGlobal(pos)), QPoint(), QPoint(0, delta),
                Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &e);
}

// Median [ms]: robust against the odd slow frame on a shared machine.
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

class ViewTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();  // every function draws cturtle: init() skips each
    cloud_ = load_cturtle();
    QVERIFY2(cloud_, "cturtle.pcd is present but unreadable");
    QCOMPARE(cloud_->size(), std::size_t{167198});
    view_ = std::make_unique<VtkView>();
    view_->resize(1200, 760);
    // Fixed budgets here; adaptive_budget_keeps_frames_near_the_target tests the adaptation.
    view_->set_adaptive_budget(false);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
  }
  void cleanup() { view_.reset(); }

  void draws_the_cloud() {
    view_->set_cloud_layer("input", cloud_, ColorMode::kHeight);
    QVERIFY(wait_full_frame(*view_));
    QCOMPARE(view_->drawn_points(), cloud_->size());
    const QImage shot = view_->grabFramebuffer();
    save_screenshot(shot, "view-cturtle-height.png");
    const double share = share_differing(shot, view_->background());
    qInfo("non-background share of the view: %.1f %%", 100 * share);
    QVERIFY2(share > 0.02, "the view shows (almost) only background");
  }

  void budget_applies_while_the_camera_moves() {
    constexpr std::size_t kBudget = 50000;
    view_->set_point_budget(kBudget);
    view_->set_cloud_layer("input", cloud_, ColorMode::kIntensity);
    QVERIFY(wait_full_frame(*view_));
    std::vector<double> full_ms, moving_ms;
    for (int i = 0; i < 5; ++i) full_ms.push_back(wait_frame(*view_));
    QCOMPARE(view_->drawn_points(), cloud_->size());

    // Drag: button down, then moves; every frame in between keeps the budget.
    const QPoint c = view_->rect().center();
    send_mouse(*view_, QEvent::MouseButtonPress, c, Qt::LeftButton);
    QVERIFY(view_->interacting());
    for (int i = 1; i <= 6; ++i) {
      QSignalSpy frames(view_.get(), &VtkView::frame_rendered);
      send_mouse(*view_, QEvent::MouseMove, c + QPoint(15 * i, 5 * i), Qt::LeftButton);
      QVERIFY(frames.wait(20000));
      moving_ms.push_back(frames.takeFirst().at(0).toDouble());
      QVERIFY(view_->drawn_points() <= kBudget);
      QVERIFY(view_->drawn_points() > kBudget * 9 / 10);
      QVERIFY(!view_->last_frame_full());
    }
    const QImage moving = view_->grabFramebuffer();
    save_screenshot(moving, "view-cturtle-interacting.png");
    send_mouse(*view_, QEvent::MouseButtonRelease, c + QPoint(90, 30), Qt::NoButton);
    QVERIFY(view_->interacting());  // still within settle_ms() of the last movement

    // The quiet period ends: a full frame follows by itself.
    QTRY_VERIFY_WITH_TIMEOUT(!view_->interacting(), VtkView::settle_ms() * 10);
    QVERIFY(wait_full_frame(*view_));
    QCOMPARE(view_->drawn_points(), cloud_->size());

    // Wheel zoom: budget during, full after.
    send_wheel(*view_, c, 120);
    QVERIFY(view_->interacting());
    QCOMPARE(wait_frame(*view_) >= 0, true);
    QVERIFY(view_->drawn_points() <= kBudget);
    QTRY_VERIFY_WITH_TIMEOUT(!view_->interacting(), VtkView::settle_ms() * 10);
    QVERIFY(wait_full_frame(*view_));
    QCOMPARE(view_->drawn_points(), cloud_->size());
    qInfo("167k points, median frame: full %.1f ms, interactive (%zu-point budget) %.1f ms",
          median(full_ms), kBudget, median(moving_ms));
  }

  void adaptive_budget_keeps_frames_near_the_target() {
    // A budget of the whole cloud: on software GL a frame of 167k points takes far longer
    // than the 70 ms target, so the adaptive budget must cut it; where the GL is fast
    // enough, it must leave it alone.
    view_->set_adaptive_budget(true);
    view_->set_point_budget(cloud_->size() - 1);
    view_->set_cloud_layer("input", cloud_, ColorMode::kHeight);
    QVERIFY(wait_full_frame(*view_));
    std::vector<double> ms;
    std::vector<std::size_t> drawn;
    for (int i = 0; i < 16; ++i) {
      QSignalSpy frames(view_.get(), &VtkView::frame_rendered);
      view_->orbit_camera(2.0);
      QVERIFY(frames.wait(30000));
      ms.push_back(frames.takeFirst().at(0).toDouble());
      drawn.push_back(view_->drawn_points());
    }
    const double first = median({ms[0], ms[1], ms[2]});
    const double last = median(std::vector<double>(ms.end() - 5, ms.end()));
    qInfo("adaptive budget: first frames %.0f ms with %zu points, last %.0f ms with %zu points",
          first, drawn[0], last, drawn.back());
    QVERIFY(view_->budget_in_use() >= VtkView::kMinBudget);
    if (first > 2 * VtkView::frame_target_ms()) {
      QVERIFY(view_->budget_in_use() < view_->point_budget());
      QVERIFY(drawn.back() < drawn[0]);
      QVERIFY2(last < first, "the smaller budget did not make frames faster");
    } else if (first < VtkView::frame_target_ms() / 2) {
      QCOMPARE(view_->budget_in_use(), view_->point_budget());
    }
    QTRY_VERIFY_WITH_TIMEOUT(!view_->interacting(), VtkView::settle_ms() * 10);
    QVERIFY(wait_full_frame(*view_));
    QCOMPARE(view_->drawn_points(), cloud_->size());
  }

  void budget_is_shared_between_layers() {
    view_->set_point_budget(60000);
    view_->set_cloud_layer("a", cloud_, ColorMode::kHeight);
    view_->set_cloud_layer("b", cloud_, ColorMode::kSolid, QColor(255, 0, 0));
    QCOMPARE(view_->total_points(), 2 * cloud_->size());
    const QPoint c = view_->rect().center();
    send_mouse(*view_, QEvent::MouseButtonPress, c, Qt::LeftButton);
    QSignalSpy frames(view_.get(), &VtkView::frame_rendered);
    send_mouse(*view_, QEvent::MouseMove, c + QPoint(20, 0), Qt::LeftButton);
    QVERIFY(frames.wait(20000));
    QVERIFY(view_->drawn_points() <= 60000u);
    // Hiding one layer gives its share to the other.
    view_->set_layer_visible("b", false);
    QVERIFY(wait_frame(*view_) >= 0);
    QVERIFY(view_->drawn_points() <= 60000u);
    QVERIFY(view_->drawn_points() > 50000u);
    send_mouse(*view_, QEvent::MouseButtonRelease, c + QPoint(20, 0), Qt::NoButton);
    QTRY_VERIFY_WITH_TIMEOUT(!view_->interacting(), VtkView::settle_ms() * 10);
    QVERIFY(wait_full_frame(*view_));
    QCOMPARE(view_->drawn_points(), cloud_->size());
  }

  void layers_are_listed_replaced_and_removed() {
    QSignalSpy changed(view_.get(), &VtkView::layers_changed);
    view_->set_cloud_layer("input", cloud_, ColorMode::kHeight);
    view_->set_polyline_layer("path", {{0, 0, 1.5}, {1, 0, 1.5}, {1, 1, 1.6}}, Qt::red);
    Roi roi;
    roi.min_x = roi.min_y = -1;
    roi.max_x = roi.max_y = 1;
    roi.min_z = 1.4;
    roi.max_z = 2;
    view_->set_box_layer("roi", roi, Qt::cyan);
    QCOMPARE(view_->layer_ids(), (std::vector<std::string>{"input", "path", "roi"}));
    QCOMPARE(view_->total_points(), cloud_->size());  // lines and boxes are not budgeted
    view_->set_layer_visible("input", false);
    view_->set_cloud_layer("input", cloud_, ColorMode::kIntensity);  // replaced: stays hidden
    QVERIFY(!view_->layer_visible("input"));
    QCOMPARE(view_->layer_ids().size(), std::size_t{3});
    QVERIFY(wait_full_frame(*view_));
    QCOMPARE(view_->drawn_points(), std::size_t{0});
    view_->remove_layer("path");
    QCOMPARE(view_->layer_ids(), (std::vector<std::string>{"input", "roi"}));
    QVERIFY(changed.count() >= 5);
    QVERIFY(!view_->layer_color_mode("roi").has_value());
    QCOMPARE(*view_->layer_color_mode("input"), ColorMode::kIntensity);
  }

  void solid_colour_reaches_the_screen() {
    view_->set_cloud_layer("input", cloud_, ColorMode::kSolid, QColor(250, 20, 20));
    QVERIFY(wait_full_frame(*view_));
    const QImage shot = view_->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    std::size_t red = 0;
    for (int y = 0; y < shot.height(); y += 2) {
      for (int x = 0; x < shot.width(); x += 2) {
        const QRgb p = shot.pixel(x, y);
        red += qRed(p) > 200 && qGreen(p) < 60 && qBlue(p) < 60;
      }
    }
    QVERIFY2(red > static_cast<std::size_t>(shot.width() * shot.height() / 4 / 50),
             "too few pixels in the layer's solid colour");
  }

 private:
  std::shared_ptr<const Cloud> cloud_;
  std::unique_ptr<VtkView> view_;
};

std::unique_ptr<QObject> make_view_test() { return std::make_unique<ViewTest>(); }

}  // namespace agrimap::gui_test

#include "view_test.moc"
