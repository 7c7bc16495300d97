# Unit tests of libcore/kinematics, checked against independent references (reference.hpp).
add_executable(helix_test_kinematics
  rotation_test.cpp
  euler_test.cpp
  track_test.cpp
  trim_helix_test.cpp
  jet_test.cpp
  geodesy_test.cpp)
target_link_libraries(helix_test_kinematics PRIVATE helix_kinematics Ceres::ceres GTest::gtest_main helix_warnings)
gtest_discover_tests(helix_test_kinematics TEST_PREFIX "kinematics.")
