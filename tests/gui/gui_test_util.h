// Helpers shared by the GUI tests: test data, waiting for frames, judging screenshots.
#pragma once

#include <QColor>
#include <QImage>
#include <QString>
#include <memory>

#include "model/point_types.h"

namespace agrimap::render {
class VtkView;
}

namespace agrimap::gui_test {

// ${PROJECT_SOURCE_DIR}/../shared/data/cloud3d/pcl/cturtle.pcd
QString cturtle_path();
// False when the shared data folder is absent (an outside checkout): tests then skip.
bool shared_data_present();
// Reads cturtle through agrimap's reader; fails the calling test when unreadable.
std::shared_ptr<const agrimap::Cloud> load_cturtle();

// Requests frames until one is drawn with no budget applied, or `timeout_ms` passes.
bool wait_full_frame(agrimap::render::VtkView& view, int timeout_ms = 20000);
// Waits for the next frame; returns its time [ms] or a negative value on timeout.
double wait_frame(agrimap::render::VtkView& view, int timeout_ms = 20000);

// Share [0, 1] of pixels whose colour differs from `background` by more than `tolerance` in
// any channel.
double share_differing(const QImage& image, QColor background, int tolerance = 6);
// Saves under AGRIMAP_SCREENSHOT_DIR; returns the path.
QString save_screenshot(const QImage& image, const QString& name);

}  // namespace agrimap::gui_test
