pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)
add_library(coral_viz heatmap.cc)
target_link_libraries(coral_viz PUBLIC coral_core PRIVATE PkgConfig::CAIRO)
coral_app_link(coral_viz)
