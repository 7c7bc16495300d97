# helix_config: helpers the configuration loaders and file writers of every module share
# (yaml_fields.hpp: the YAML field mechanics and the "<file>: <field>: <problem>" errors;
# atomic_file.hpp: atomic writes and bounded reads).
add_library(helix_config STATIC atomic_file.cpp)
target_include_directories(helix_config PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_config PUBLIC yaml-cpp PRIVATE helix_warnings)
