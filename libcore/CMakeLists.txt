# libcore: pure computation. No DDS, no threads, no clocks; plain structs in and out.
# One folder, one target per module; a module depends only on modules listed before it.
add_subdirectory(config)
add_subdirectory(kinematics)
add_subdirectory(vehicle)
add_subdirectory(library)
add_subdirectory(smoother)
add_subdirectory(primitives)
add_subdirectory(builder)
add_subdirectory(sim)
add_subdirectory(estimator)
add_subdirectory(control)
add_subdirectory(evaluation)
add_subdirectory(flight)
add_subdirectory(launch)

# The module names, in that order, for the unit tests' folders (tests/unit).
get_property(module_dirs DIRECTORY PROPERTY SUBDIRECTORIES)
set(HELIX_LIBCORE_MODULES "")
foreach(dir IN LISTS module_dirs)
  get_filename_component(module ${dir} NAME)
  list(APPEND HELIX_LIBCORE_MODULES ${module})
endforeach()
set(HELIX_LIBCORE_MODULES ${HELIX_LIBCORE_MODULES} PARENT_SCOPE)
