# GoogleTest unit tests, one folder per libcore module and one for services/convert (ctest
# label: unit).
set_property(DIRECTORY PROPERTY LABELS unit)
add_subdirectory(kinematics)
add_subdirectory(vehicle)
add_subdirectory(library)
add_subdirectory(smoother)
add_subdirectory(primitives)
add_subdirectory(sim)
add_subdirectory(builder)
add_subdirectory(estimator)
add_subdirectory(estimate_convert)
add_subdirectory(control)
add_subdirectory(convert)
