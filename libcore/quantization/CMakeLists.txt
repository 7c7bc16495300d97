# helix_quantization: the price of quantization (issue 16): a compatibilized transition against
# the continuous minimum-time problem of the same task, same model and constraints.
add_library(helix_quantization STATIC quantization_price.cpp)
target_include_directories(helix_quantization PUBLIC ${PROJECT_SOURCE_DIR}/libcore)
target_link_libraries(helix_quantization PUBLIC helix_primitives helix_smoother helix_library
                                         PRIVATE helix_warnings)
