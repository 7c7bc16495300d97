# helix-view: the live page (docs/view.md). The model and the event stream are unit-tested in
# tests/unit/view; the page is served by cpp-httplib (Debian's libcpp-httplib-dev).
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

add_library(helix_view_model STATIC view_model.cpp event_stream.cpp)
target_include_directories(helix_view_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_view_model PUBLIC helix_idl PRIVATE helix_convert
  nlohmann_json::nlohmann_json helix_warnings)

add_executable(helix-view main.cpp web_server.cpp)
target_compile_definitions(helix-view PRIVATE
  HELIX_VIEW_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
target_link_libraries(helix-view PRIVATE helix_view_model helix_dds PkgConfig::CPP_HTTPLIB
  helix_warnings)
install(TARGETS helix-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
