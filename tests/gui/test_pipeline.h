// A built-in pipeline for the GUI tests: one parameter of every type, a cross-field check
// (b > a) and one slow per-frame step, so the tests need no plugin from disk.
#pragma once

#include <memory>

#include "pipeline/registry.h"

namespace agrimap::gui_test {

// Pipeline "gui_test": input "cloud" (PointCloud2); step "slow_copy" waits `delay` [s]
// (cancellable) and outputs "copy", every second point of the input.
void add_test_plugin(agrimap::pipeline::PluginRegistry& registry);

}  // namespace agrimap::gui_test
