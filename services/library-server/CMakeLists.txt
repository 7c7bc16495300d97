# helix-library-server, and the parallel library build shared with `helix library build`.
add_library(helix_library_runner STATIC library_runner.cpp)
target_include_directories(helix_library_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_library_runner PUBLIC helix_builder PRIVATE helix_warnings)

# The checks a PrimitiveRequest gets before any solve (the server's and the fuzzer's).
add_library(helix_request_check STATIC request_check.cpp)
target_include_directories(helix_request_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_request_check PUBLIC helix_builder helix_convert PRIVATE helix_warnings)

add_executable(helix-library-server main.cpp)
target_link_libraries(helix-library-server PRIVATE helix_library_runner helix_request_check helix_dds helix_convert
  helix_vehicle helix_warnings)
install(TARGETS helix-library-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
