// Frames per second of the 3D view with a large cloud while the camera moves, drawn in full
// and with the interactive point budget, on whatever OpenGL the display has (llvmpipe under
// Xvfb in CI). The cloud is the real cturtle scan tiled on a grid until it holds the
// requested number of points, so the frame sees real structure, not a synthetic pattern.
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/tests/gui_render_bench [points] [frames]
// Prints one line per mode and the ratio budgeted / full, both measured in this run.
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "gui_test_util.h"
#include "render/vtk_view.h"

namespace {

std::shared_ptr<const agrimap::Cloud> tiled(const agrimap::Cloud& tile, std::size_t points) {
  auto out = std::make_shared<agrimap::Cloud>();
  out->reserve(points);
  float lo[2] = {1e30f, 1e30f}, hi[2] = {-1e30f, -1e30f};
  for (const auto& p : tile) {
    lo[0] = std::min(lo[0], p.x), hi[0] = std::max(hi[0], p.x);
    lo[1] = std::min(lo[1], p.y), hi[1] = std::max(hi[1], p.y);
  }
  const std::size_t tiles = (points + tile.size() - 1) / tile.size();
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(tiles))));
  for (std::size_t t = 0; out->size() < points; ++t) {
    const float dx = static_cast<float>(t % side) * (hi[0] - lo[0]);
    const float dy = static_cast<float>(t / side) * (hi[1] - lo[1]);
    for (const auto& p : tile) {
      if (out->size() == points) break;
      agrimap::PointXYZIRT q = p;
      q.x += dx;
      q.y += dy;
      out->push_back(q);
    }
  }
  return out;
}

struct Figures {
  double fps = 0.0;
  double mean_ms = 0.0;  // [ms] paintGL to frameSwapped, per frame
  std::size_t drawn = 0;
};

// Moves the camera by 1 degree per frame for `frames` frames (after 3 warm-up frames).
Figures orbit(agrimap::render::VtkView& view, int frames) {
  QSignalSpy spy(&view, &agrimap::render::VtkView::frame_rendered);
  auto one = [&] {
    view.orbit_camera(1.0);
    const int before = static_cast<int>(spy.count());
    while (spy.count() == before) {
      if (!spy.wait(60000)) return false;
    }
    return true;
  };
  for (int i = 0; i < 3; ++i) one();
  spy.clear();
  QElapsedTimer clock;
  clock.start();
  double gl_ms = 0.0;
  for (int i = 0; i < frames; ++i) {
    if (!one()) break;
    gl_ms += spy.last().at(0).toDouble();
  }
  const double s = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
  return {frames / s, gl_ms / frames, view.drawn_points()};
}

}  // namespace

int main(int argc, char** argv) {
  agrimap::render::set_default_surface_format();
  QApplication app(argc, argv);
  const std::size_t points = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 5000000;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 40;
  if (!agrimap::gui_test::shared_data_present()) {
    std::fprintf(stderr, "render_bench: shared data folder absent\n");
    return 2;
  }
  auto tile = agrimap::gui_test::load_cturtle();
  if (!tile || tile->empty()) return 2;
  const auto cloud = tiled(*tile, points);

  agrimap::render::VtkView view;
  view.resize(1280, 800);
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) return 2;
  QElapsedTimer load;
  load.start();
  view.set_cloud_layer("cloud", cloud, agrimap::render::ColorMode::kHeight);
  view.reset_camera();
  if (!agrimap::gui_test::wait_full_frame(view, 120000)) return 2;
  std::printf("cloud: %zu points, first full frame after %.0f ms, view 1280x800\n", cloud->size(),
              static_cast<double>(load.elapsed()));

  view.set_adaptive_budget(false);
  view.set_point_budget(points + 1);  // nothing is left out: every frame draws the cloud
  const Figures full = orbit(view, std::max(5, frames / 4));
  std::printf("full:     %8zu points drawn  %6.2f frames/s  (%.0f ms GL per frame)\n", full.drawn,
              full.fps, full.mean_ms);
  const std::size_t budgets[] = {1000000, 500000, 300000, 150000};
  double default_fps = 0.0;
  for (std::size_t b : budgets) {
    view.set_point_budget(b);
    const Figures f = orbit(view, frames);
    std::printf("budget:   %8zu points drawn  %6.2f frames/s  (%.0f ms GL per frame)  x%.1f\n",
                f.drawn, f.fps, f.mean_ms, f.fps / full.fps);
    if (b == 300000) default_fps = f.fps;
  }
  std::printf("fixed default budget (300000): %.2f frames/s, %.1fx the full draw\n", default_fps,
              default_fps / full.fps);
  // What the workbench does: the default budget, adapted to the measured frame rate.
  view.set_point_budget(300000);
  view.set_adaptive_budget(true);
  (void)orbit(view, 10);  // lets the budget settle
  const Figures adaptive = orbit(view, frames);
  std::printf("adaptive: %8zu points drawn  %6.2f frames/s  (%.0f ms GL per frame)  x%.1f\n",
              adaptive.drawn, adaptive.fps, adaptive.mean_ms, adaptive.fps / full.fps);
  return 0;
}
