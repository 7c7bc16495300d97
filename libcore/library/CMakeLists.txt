# helix_library: the motion library of trims and maneuvers (paper section II-D), its queries, its
# validation, its versioned binary image (docs/library-format.md) and that image on disk.
add_library(helix_library STATIC motion_library.cpp validation.cpp library_codec.cpp
                                 library_file.cpp)
target_include_directories(helix_library PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_library PUBLIC helix_vehicle helix_kinematics Eigen3::Eigen
                                    PRIVATE helix_config helix_warnings)
