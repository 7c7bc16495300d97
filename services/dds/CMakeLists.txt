# The one DDS layer shared by every service: participants from XML QoS profiles,
# typed readers/writers, shutdown signals, health heartbeats, the topic catalog.
add_library(helix_dds STATIC
  src/environment.cpp
  src/health_reporter.cpp
  src/participant.cpp
  src/qos_profiles.cpp
  src/security.cpp
  src/service_main.cpp
  src/shutdown.cpp
  src/topic_catalog.cpp
  src/topic_injector.cpp
  src/topic_tap.cpp)
target_include_directories(helix_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(OpenSSL REQUIRED)
target_link_libraries(helix_dds PUBLIC helix_idl fastrtps fastcdr CLI11::CLI11
  PRIVATE OpenSSL::Crypto helix_warnings)
target_compile_definitions(helix_dds
  PUBLIC HELIX_VERSION="${PROJECT_VERSION}"
  PRIVATE HELIX_DEFAULT_QOS_FILE="${PROJECT_SOURCE_DIR}/deploy/qos/helix-qos.xml")
