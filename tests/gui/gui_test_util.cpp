#include "gui_test_util.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTest>
#include <cstdlib>

#include "io/cloud/cloud_io.h"
#include "render/vtk_view.h"

namespace agrimap::gui_test {

namespace {
int data_skip_count = 0;
}

QString shared_data_path(const QString& relative) {
  const QString dir = QString::fromStdString(agrimap::test::shared_data_dir());
  return relative.isEmpty() ? dir : dir + "/" + relative;
}

QString cturtle_path() { return shared_data_path("cloud3d/pcl/cturtle.pcd"); }

bool shared_data_present() { return QFileInfo(shared_data_path()).isDir(); }

void count_data_skip() { ++data_skip_count; }

int exit_code(int failed, int skip_code) {
  if (failed != 0) return 1;
  return data_skip_count > 0 ? skip_code : 0;
}

std::shared_ptr<const agrimap::Cloud> load_cturtle() {
  auto frame = agrimap::io::read_cloud_file(cturtle_path().toStdString());
  if (!frame.ok()) {
    qWarning("cannot read %s: %s", qPrintable(cturtle_path()), frame.error().c_str());
    return nullptr;
  }
  return frame->cloud;
}

double wait_frame(agrimap::render::VtkView& view, int timeout_ms) {
  QSignalSpy spy(&view, &agrimap::render::VtkView::frame_rendered);
  view.update();
  if (!spy.wait(timeout_ms)) return -1.0;
  return spy.takeFirst().at(0).toDouble();
}

bool wait_full_frame(agrimap::render::VtkView& view, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    if (wait_frame(view, timeout_ms) < 0) return false;
    if (view.last_frame_full() && !view.interacting()) return true;
  }
  return false;
}

double share_differing(const QImage& image, QColor background, int tolerance) {
  if (image.isNull()) return 0.0;
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  std::size_t differing = 0;
  for (int y = 0; y < img.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x) {
      const QRgb c = row[x];
      differing += std::abs(qRed(c) - background.red()) > tolerance ||
                   std::abs(qGreen(c) - background.green()) > tolerance ||
                   std::abs(qBlue(c) - background.blue()) > tolerance;
    }
  }
  return static_cast<double>(differing) / (static_cast<double>(img.width()) * img.height());
}

QString save_screenshot(const QImage& image, const QString& name) {
  const QString dir = QStringLiteral(AGRIMAP_SCREENSHOT_DIR);
  QDir().mkpath(dir);
  const QString path = dir + "/" + name;
  if (!image.save(path, "PNG")) qWarning("cannot save %s", qPrintable(path));
  return path;
}

}  // namespace agrimap::gui_test
