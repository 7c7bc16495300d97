# helix_launch: the pure part of `helix launch` (docs/launch.md): the system file (parsing,
# validation, ${NAME} substitution), the start order and the supervisor's decisions. Processes,
# signals and DDS are the launcher's (services/launch).
add_library(helix_launch STATIC system_file.cpp start_order.cpp supervisor.cpp)
target_include_directories(helix_launch PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_launch PUBLIC yaml-cpp PRIVATE helix_config helix_warnings)
