pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)
add_library(coral_viz figure.cc heatmap.cc histogram.cc line_chart.cc trajectory.cc)
target_link_libraries(coral_viz PUBLIC coral_core PkgConfig::CAIRO)
coral_app_link(coral_viz)
