# helix_vehicle: the helicopter flight-dynamics model (issue 3). The model is header-only and
# templated on the scalar (double or ceres::Jet); the data-file loader and the linearisation
# are compiled into helix_vehicle_core.
add_library(helix_vehicle_core STATIC vehicle_file.cpp linearize.cpp flight_condition.cpp)
target_include_directories(helix_vehicle_core PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_vehicle_core PUBLIC helix_kinematics Eigen3::Eigen yaml-cpp Ceres::ceres
                                         PRIVATE helix_config helix_warnings)

add_library(helix_vehicle INTERFACE)
target_link_libraries(helix_vehicle INTERFACE helix_vehicle_core)

# Folder of the shipped vehicle data files, for tests and tools.
set(HELIX_VEHICLE_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data CACHE INTERNAL "vehicle data files")
