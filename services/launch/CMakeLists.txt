# helix_launcher: `helix launch` (docs/launch.md): libcore/launch's decisions carried out with
# process groups, log files, signals and the helix/health topic.
add_library(helix_launcher STATIC launcher.cpp child_process.cpp)
target_include_directories(helix_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_launcher PUBLIC helix_launch PRIVATE helix_dds helix_health_convert
  helix_warnings)
