# libcore: pure computation. No DDS, no threads, no clocks; plain structs in and out.
# One folder, one target per module; a module depends only on modules listed before it.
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
