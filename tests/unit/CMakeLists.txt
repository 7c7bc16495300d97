# GoogleTest unit tests (ctest label: unit).
set_property(DIRECTORY PROPERTY LABELS unit)
# A folder per libcore module (evaluation is tested through the estimator and flight tests) and
# the service-side code that has unit tests: the IDL conversions, the recorder and the view.
set(helix_unit_folders ${HELIX_LIBCORE_MODULES} convert estimate_convert record view)
list(REMOVE_ITEM helix_unit_folders evaluation)
foreach(folder IN LISTS helix_unit_folders)
  add_subdirectory(${folder})
endforeach()

# helix_unit_tests builds every unit test executable and nothing else (the sanitizer pass).
add_custom_target(helix_unit_tests)
get_property(helix_unit_dirs DIRECTORY PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS helix_unit_dirs)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      add_dependencies(helix_unit_tests ${target})
    endif()
  endforeach()
endforeach()
