# helix_builder: a motion library build as pure tasks (definition file, rules, assembly).
# Running the tasks in parallel is the caller's business (services/).
add_library(helix_builder STATIC library_definition.cpp library_build.cpp library_edit.cpp)
target_include_directories(helix_builder PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_builder PUBLIC helix_primitives helix_library yaml-cpp
                                    PRIVATE helix_config helix_warnings)
