# helix_config: header-only helpers the configuration loaders of every module share
# (yaml_fields.hpp: the YAML field mechanics and the "<file>: <field>: <problem>" errors).
add_library(helix_config INTERFACE)
target_include_directories(helix_config INTERFACE ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_config INTERFACE yaml-cpp)
