pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)
find_package(GIF REQUIRED)  # giflib: the animated GIFs of particles.cc
add_library(coral_viz figure.cc heatmap.cc histogram.cc line_chart.cc particles.cc trajectory.cc)
target_link_libraries(coral_viz PUBLIC coral_core PkgConfig::CAIRO PRIVATE GIF::GIF)
coral_app_link(coral_viz)

coral_test(viz_test SOURCES particles_test.cc trajectory_test.cc LIBS coral_viz GIF::GIF)
