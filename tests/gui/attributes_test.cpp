// First-contact item 8, attributes: a LAS tile coloured by any per-point field of its records
// (return number, GPS time, point source id ...) from the Layers dock, with a legend that names
// the field; points filtered by class (hidden classes are neither drawn nor picked); both kept
// when the layer is replaced by a new frame of the same stream.
#include <QAction>
#include <QComboBox>
#include <QMenu>
#include <QTest>
#include <QToolButton>
#include <cstdlib>
#include <optional>

#include "gui_test_classes.h"
#include "gui_test_util.h"
#include "render/vtk_view.h"
#include "window_fixture.h"
#include "workbench/layers_dock.h"
#include "workbench/main_window.h"
#include "workbench/session_worker.h"
#include "workbench/view_panel.h"

namespace agrimap::gui_test {

class AttributesTest : public QObject {
  Q_OBJECT

  void open(const QString& path) {
    QVERIFY(window_->open_file(path).ok());
    while (window_->worker()->busy()) QTest::qWait(20);
  }
  // Counts the pixels of `image` within 12 of `c` per channel.
  static int pixels_like(const QImage& image, QColor c) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QColor p = image.pixelColor(x, y);
        if (std::abs(p.red() - c.red()) <= 12 && std::abs(p.green() - c.green()) <= 12 &&
            std::abs(p.blue() - c.blue()) <= 12) {
          ++n;
        }
      }
    }
    return n;
  }
  // The point nearest the view's centre, searched outwards (the tile has gaps).
  static std::optional<render::VtkView::PointPick> centre_pick(render::VtkView& view) {
    for (int r = 0; r < 200; r += 10) {
      for (int dx : {-r, 0, r}) {
        auto pick = view.pick_point(QPointF(view.width() / 2.0 + dx, view.height() / 2.0 + r));
        if (pick) return pick;
      }
    }
    return std::nullopt;
  }
  QAction* class_action(int code) {
    for (QAction* a : window_->layers_dock()->classes_button()->menu()->actions()) {
      if (a->isCheckable() && a->data().toInt() == code) return a;
    }
    return nullptr;
  }

 private slots:
  void initTestCase() { QVERIFY(fixture_.start()); }
  void cleanupTestCase() { fixture_.window.reset(); }

  void a_las_tile_is_coloured_by_a_record_field() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    open(shared_data_path("aerial/mvk-thin.las"));  // LAS 1.2 format 1: returns, GPS time
    render::VtkView& view = *window_->view();
    auto* colour = window_->layers_dock()->colour_box();
    for (const char* field : {"return_number", "gps_time", "point_source_id", "scan_angle"}) {
      QVERIFY2(colour->findData(QString(field), Qt::UserRole + 1) >= 0, field);
    }
    QVERIFY2(colour->findData(QString("nir"), Qt::UserRole + 1) < 0, "format 1 has no NIR");
    const int row = colour->findData(QString("gps_time"), Qt::UserRole + 1);
    colour->setCurrentIndex(row);
    emit colour->activated(row);
    QCOMPARE(view.layer_color_field("input"), std::string("gps_time"));
    QVERIFY(view.layer_color_mode("input") == render::ColorMode::kField);
    // The legend names the field and its unit, with the GPS time origin it is relative to.
    const QString legend = QString::fromStdString(view.legend_text());
    QVERIFY2(legend.startsWith("gps_time [s] ") && legend.contains("since"), qPrintable(legend));
    view.view_top_down();
    QVERIFY(wait_full_frame(view));
    save_screenshot(window_->screenshot(), "view-las-gps-time.png");
    // A categorical field: one swatch per value.
    const int returns = colour->findData(QString("return_number"), Qt::UserRole + 1);
    colour->setCurrentIndex(returns);
    emit colour->activated(returns);
    const QString swatches = QString::fromStdString(view.legend_text());
    QVERIFY2(swatches.contains("return_number 1\n") && swatches.contains("return_number 2\n"),
             qPrintable(swatches));
    // The picked point shows its record fields.
    QVERIFY(wait_full_frame(view));
    const auto pick = centre_pick(view);
    QVERIFY2(pick && pick->frame, "a point near the centre of the tile");
    const QString info = workbench::ViewPanel::describe(*pick);
    for (const char* field : {"return_number ", "gps_time ", "point_source_id ", "scan_angle "}) {
      QVERIFY2(info.contains(field), qPrintable(info));
    }
    // A replaced layer (a new frame of the stream) keeps the field the user chose.
    view.set_cloud_layer("input", pick->frame, render::ColorMode::kField);
    QCOMPARE(view.layer_color_field("input"), std::string("return_number"));
  }

  void classes_can_be_hidden_and_are_not_picked() {
    AGRIMAP_GUI_REQUIRE_SHARED_DATA();
    open(shared_data_path("aerial/mvk-thin.las"));
    render::VtkView& view = *window_->view();
    auto* colour = window_->layers_dock()->colour_box();
    const int row = colour->findData(static_cast<int>(render::ColorMode::kClass));
    colour->setCurrentIndex(row);
    emit colour->activated(row);
    const auto counts = view.layer_class_counts("input");
    std::size_t ground = 0, all = 0;
    for (const auto& [code, n] : counts) {
      all += n;
      if (code == 2) ground = n;
    }
    QVERIFY2(ground > 0 && ground < all, "mvk-thin has ground and other classes");
    QVERIFY(window_->layers_dock()->classes_button()->isEnabled());
    QCOMPARE(window_->layers_dock()->classes_button()->text(),
             QString("all %1 shown").arg(counts.size()));
    view.view_top_down();
    QVERIFY(wait_full_frame(view));
    const QColor brown(170, 110, 40);  // ASPRS ground
    const int before = pixels_like(window_->view()->grabFramebuffer(), brown);
    QVERIFY2(before > 200, qPrintable(QString::number(before)));
    QAction* a = class_action(2);
    QVERIFY(a && a->isChecked());
    a->trigger();  // unticks ground
    QCOMPARE(view.layer_hidden_classes("input"), std::vector<std::uint8_t>{2});
    QCOMPARE(view.total_points(), all - ground);
    QCOMPARE(window_->layers_dock()->classes_button()->text(),
             QString("%1 of %2 shown").arg(counts.size() - 1).arg(counts.size()));
    QVERIFY(wait_full_frame(view));
    const int after = pixels_like(window_->view()->grabFramebuffer(), brown);
    QVERIFY2(after * 20 < before, qPrintable(QString("%1 -> %2").arg(before).arg(after)));
    QVERIFY2(!QString::fromStdString(view.legend_text()).contains("2 ground"),
             "the legend lists the classes drawn");
    save_screenshot(window_->screenshot(), "view-las-ground-hidden.png");
    // No pick anywhere lands on a hidden ground point.
    for (int y = 20; y < view.height(); y += 40) {
      for (int x = 20; x < view.width(); x += 40) {
        const auto pick = view.pick_point(QPointF(x, y));
        if (pick && pick->frame) QVERIFY(pick->frame->labels.at(pick->index) != 2);
      }
    }
    // The layer replaced by the same stream's frame keeps the filter.
    const auto layer_frame = centre_pick(view);
    QVERIFY(layer_frame && layer_frame->frame);
    view.set_cloud_layer("input", layer_frame->frame, render::ColorMode::kClass);
    QCOMPARE(view.layer_hidden_classes("input"), std::vector<std::uint8_t>{2});
    QCOMPARE(view.total_points(), all - ground);
    // "Show all" brings them back.
    window_->layers_dock()->classes_button()->menu()->actions().front()->trigger();
    QVERIFY(view.layer_hidden_classes("input").empty());
    QCOMPARE(view.total_points(), all);
  }

 private:
  WindowFixture fixture_;
  std::unique_ptr<workbench::MainWindow>& window_ = fixture_.window;
};

std::unique_ptr<QObject> make_attributes_test() { return std::make_unique<AttributesTest>(); }

}  // namespace agrimap::gui_test

#include "attributes_test.moc"
