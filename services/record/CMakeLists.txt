# Recording every topic of a run (docs/recording.md): the MCAP file (pure bytes in and out,
# unit-tested in tests/unit/record), the IDL schemas it carries, the recorder (DDS taps -> file)
# and the export of a recording to CSV; `helix record` uses them.
add_library(helix_recording STATIC recording_format.cpp idl_schema.cpp)
target_include_directories(helix_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helix_recording PRIVATE helix_idl_text helix_warnings)

add_library(helix_recorder STATIC recorder.cpp recording_export.cpp replayer.cpp
  foxglove_channels.cpp)
target_link_libraries(helix_recorder PUBLIC helix_recording helix_flight helix_control_convert helix_dds
  helix_vehicle_convert helix_foxglove_idl PRIVATE helix_warnings)
