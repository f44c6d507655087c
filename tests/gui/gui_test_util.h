// Helpers shared by the GUI tests: test data, waiting for frames, judging screenshots.
#pragma once

#include <QColor>
#include <QImage>
#include <QString>
#include <memory>

#include "model/point_types.h"
#include "test_files.h"

namespace agrimap::render {
class VtkView;
}

namespace agrimap::gui_test {

// A file of the shared data folder (agrimap::test::shared_data_dir(): ../shared/data, or the
// environment's AGRIMAP_SHARED_DATA_DIR), by its path relative to that folder.
QString shared_data_path(const QString& relative = {});
// shared_data_path("cloud3d/pcl/cturtle.pcd")
QString cturtle_path();
// False when the shared data folder is absent (an outside checkout): tests then skip.
bool shared_data_present();
// Counts a test function skipped by AGRIMAP_GUI_REQUIRE_SHARED_DATA.
void count_data_skip();
// A test binary's exit code: 1 when a test failed, else `skip_code` (the ctest test's
// SKIP_RETURN_CODE, so that ctest reports it as skipped) when one skipped for lack of data.
int exit_code(int failed, int skip_code);

// Skips the calling test function (not its class) when the shared data folder is absent.
#define AGRIMAP_GUI_REQUIRE_SHARED_DATA()                                                       \
  do {                                                                                          \
    if (!agrimap::gui_test::shared_data_present()) {                                            \
      agrimap::gui_test::count_data_skip();                                                     \
      QSKIP(qPrintable("shared data folder absent: " + agrimap::gui_test::shared_data_path())); \
    }                                                                                           \
  } while (false)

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
