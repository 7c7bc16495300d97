# IDL <-> libcore conversions, one place per pair of types (architecture.md).
add_library(helix_convert STATIC library_convert.cpp)
target_include_directories(helix_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_convert PUBLIC helix_idl helix_library PRIVATE helix_warnings)

# helix_estimate_convert: sensor samples and the state estimate (vehicle.idl) <-> libcore/estimator
# (the contract's time helpers come from sim_convert).
add_library(helix_estimate_convert STATIC estimate_convert.cpp)
target_include_directories(helix_estimate_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_estimate_convert PUBLIC helix_idl helix_estimator helix_sim_service
  PRIVATE helix_warnings)
