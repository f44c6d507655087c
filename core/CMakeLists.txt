# libagrimap_core: data model, I/O, pipeline engine, edits, the run path and metrics.
# No Qt, no VTK.
add_subdirectory(model)
add_subdirectory(pipeline)
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(edit)
add_subdirectory(run)

# The aggregate that plugins and apps link.
add_library(agrimap_core INTERFACE)
target_link_libraries(agrimap_core INTERFACE agrimap_model agrimap_pipeline agrimap_io
                      agrimap_eval agrimap_edit agrimap_run)
