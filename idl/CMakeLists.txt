# Runs fastddsgen on every idl/*.idl into the build tree; regenerated when an IDL changes.
# Generated code is never committed.
#
# One command generates every file: fastddsgen also rewrites the outputs of the files
# an IDL includes, so per-file commands could overwrite a header being compiled.
# No -typeobject: its generated constructors re-register every type of their file
# (74 us per GoalSample, 170 ms to deserialise a 2000-sample plan), and other DDS
# vendors reject its TYPE_INFORMATION anyway (platform trap 3).
find_program(FASTDDSGEN fastddsgen REQUIRED)
file(GLOB HELIX_IDL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
set(HELIX_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${HELIX_IDL_OUT})

set(HELIX_IDL_OUTPUTS "")
set(HELIX_IDL_SOURCES "")
foreach(idl ${HELIX_IDL_FILES})
  get_filename_component(name ${idl} NAME_WE)
  list(APPEND HELIX_IDL_OUTPUTS
    ${HELIX_IDL_OUT}/${name}.cxx ${HELIX_IDL_OUT}/${name}.h
    ${HELIX_IDL_OUT}/${name}PubSubTypes.cxx ${HELIX_IDL_OUT}/${name}PubSubTypes.h)
  list(APPEND HELIX_IDL_SOURCES ${HELIX_IDL_OUT}/${name}.cxx ${HELIX_IDL_OUT}/${name}PubSubTypes.cxx)
endforeach()

add_custom_command(
  OUTPUT ${HELIX_IDL_OUTPUTS}
  COMMAND ${FASTDDSGEN} -replace -cs -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${HELIX_IDL_OUT} ${HELIX_IDL_FILES}
  DEPENDS ${HELIX_IDL_FILES}
  COMMENT "fastddsgen idl/*.idl"
  VERBATIM)

# The generated files alone (deploy/check-tidy.sh's file-by-file tree needs only the headers).
add_custom_target(helix_idl_generated DEPENDS ${HELIX_IDL_OUTPUTS})

add_library(helix_idl STATIC ${HELIX_IDL_SOURCES})
target_include_directories(helix_idl SYSTEM PUBLIC ${HELIX_IDL_OUT})
target_link_libraries(helix_idl PUBLIC fastrtps fastcdr)
set_target_properties(helix_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# PX4's types (idl/px4, module px4_msgs: PX4's contract, not helix's) in a library of their own,
# for helix-px4-bridge and its tests; helix's topic catalog and recorder do not see them.
set(HELIX_PX4_IDL ${CMAKE_CURRENT_SOURCE_DIR}/px4/px4_msgs.idl)
set(HELIX_PX4_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/px4)
file(MAKE_DIRECTORY ${HELIX_PX4_IDL_OUT})
set(HELIX_PX4_IDL_OUTPUTS ${HELIX_PX4_IDL_OUT}/px4_msgs.cxx ${HELIX_PX4_IDL_OUT}/px4_msgs.h
  ${HELIX_PX4_IDL_OUT}/px4_msgsPubSubTypes.cxx ${HELIX_PX4_IDL_OUT}/px4_msgsPubSubTypes.h)
add_custom_command(
  OUTPUT ${HELIX_PX4_IDL_OUTPUTS}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${HELIX_PX4_IDL_OUT} ${HELIX_PX4_IDL}
  DEPENDS ${HELIX_PX4_IDL}
  COMMENT "fastddsgen idl/px4/px4_msgs.idl"
  VERBATIM)
add_custom_target(helix_px4_idl_generated DEPENDS ${HELIX_PX4_IDL_OUTPUTS})
add_dependencies(helix_idl_generated helix_px4_idl_generated)
add_library(helix_px4_idl STATIC ${HELIX_PX4_IDL_OUT}/px4_msgs.cxx
  ${HELIX_PX4_IDL_OUT}/px4_msgsPubSubTypes.cxx)
target_include_directories(helix_px4_idl SYSTEM PUBLIC ${HELIX_PX4_IDL_OUT})
target_link_libraries(helix_px4_idl PUBLIC fastrtps fastcdr)
set_target_properties(helix_px4_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Foxglove's schemas the recorder writes for Foxglove's panels (idl/foxglove, module foxglove).
set(HELIX_FOXGLOVE_IDL ${CMAKE_CURRENT_SOURCE_DIR}/foxglove/foxglove.idl)
set(HELIX_FOXGLOVE_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/foxglove)
file(MAKE_DIRECTORY ${HELIX_FOXGLOVE_IDL_OUT})
set(HELIX_FOXGLOVE_IDL_OUTPUTS ${HELIX_FOXGLOVE_IDL_OUT}/foxglove.cxx
  ${HELIX_FOXGLOVE_IDL_OUT}/foxglove.h ${HELIX_FOXGLOVE_IDL_OUT}/foxglovePubSubTypes.cxx
  ${HELIX_FOXGLOVE_IDL_OUT}/foxglovePubSubTypes.h)
add_custom_command(
  OUTPUT ${HELIX_FOXGLOVE_IDL_OUTPUTS}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${HELIX_FOXGLOVE_IDL_OUT} ${HELIX_FOXGLOVE_IDL}
  DEPENDS ${HELIX_FOXGLOVE_IDL}
  COMMENT "fastddsgen idl/foxglove/foxglove.idl"
  VERBATIM)
add_custom_target(helix_foxglove_idl_generated DEPENDS ${HELIX_FOXGLOVE_IDL_OUTPUTS})
add_dependencies(helix_idl_generated helix_foxglove_idl_generated)
add_library(helix_foxglove_idl STATIC ${HELIX_FOXGLOVE_IDL_OUT}/foxglove.cxx
  ${HELIX_FOXGLOVE_IDL_OUT}/foxglovePubSubTypes.cxx)
target_include_directories(helix_foxglove_idl SYSTEM PUBLIC ${HELIX_FOXGLOVE_IDL_OUT})
target_link_libraries(helix_foxglove_idl PUBLIC fastrtps fastcdr)

# The IDL text of helix's types for the recorder's MCAP schemas (idl_files.hpp).
set(HELIX_IDL_SCHEMAS ${CMAKE_CURRENT_BINARY_DIR}/idl_text/idl_files.cpp)
add_custom_command(
  OUTPUT ${HELIX_IDL_SCHEMAS}
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${HELIX_IDL_SCHEMAS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  DEPENDS ${HELIX_IDL_FILES} ${HELIX_FOXGLOVE_IDL} ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  COMMENT "embed idl/*.idl as MCAP schemas"
  VERBATIM)
add_library(helix_idl_text STATIC ${HELIX_IDL_SCHEMAS})
target_include_directories(helix_idl_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/text)
