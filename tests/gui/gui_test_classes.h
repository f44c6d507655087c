// Factories of the test classes, so that each lives (with its Q_OBJECT) in its own file.
#pragma once

#include <QObject>
#include <memory>

namespace agrimap::gui_test {

std::unique_ptr<QObject> make_view_test();       // view_test.cpp: VtkView alone
std::unique_ptr<QObject> make_workbench_test();  // workbench_test.cpp: the main window, CLI
std::unique_ptr<QObject> make_viewing_test();    // viewing_test.cpp: timeline, layers, inspector
std::unique_ptr<QObject> make_preset_test();     // preset_test.cpp: presets in the Pipeline dock
std::unique_ptr<QObject> make_inspector_images_test();  // inspector_images_test.cpp
std::unique_ptr<QObject> make_first_contact_test();     // first_contact_test.cpp
std::unique_ptr<QObject> make_view_basics_test();       // view_basics_test.cpp
std::unique_ptr<QObject> make_attributes_test();        // attributes_test.cpp

}  // namespace agrimap::gui_test
