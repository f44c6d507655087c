# agrimap_render: VTK views inside our own Qt6 QOpenGLWidget. Debian's VTK Qt module
# (GUISupportQt) and PCL's visualisation are Qt5 builds, so neither is linked here.
add_library(agrimap_render STATIC
  camera_fit.cpp
  cloud_colors.cpp
  cloud_layer.cpp
  line_layers.cpp
  map_view.cpp
  point_budget.cpp
  roi_widget.cpp
  vtk_event_bridge.cpp
  view_decor.cpp
  vtk_view.cpp
  vtk_view_gl.cpp
  vtk_view_tools.cpp)
set_target_properties(agrimap_render PROPERTIES AUTOMOC ON)
target_include_directories(agrimap_render PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(agrimap_render
  PUBLIC agrimap_model agrimap_io Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
          VTK::RenderingUI VTK::InteractionStyle VTK::InteractionWidgets
          VTK::RenderingAnnotation VTK::RenderingFreeType)
agrimap_set_warnings(agrimap_render)
# Registers the OpenGL2 object-factory overrides (vtkRenderer -> vtkOpenGLRenderer, ...) in
# this library's translation units; without it vtkRenderer::New() returns nullptr.
vtk_module_autoinit(TARGETS agrimap_render
  MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::InteractionWidgets
          VTK::RenderingFreeType VTK::RenderingAnnotation)

agrimap_add_test(render_point_budget_test SOURCES point_budget_test.cpp LIBS agrimap_render)
agrimap_add_test(render_cloud_colors_test SOURCES cloud_colors_test.cpp LIBS agrimap_render)
agrimap_add_test(render_camera_fit_test SOURCES camera_fit_test.cpp LIBS agrimap_render)
