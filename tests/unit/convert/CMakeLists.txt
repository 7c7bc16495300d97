# Unit tests of services/convert (IDL <-> libcore): exact round trips, and a bad motion-library
# sample rejected with the validation's reason before it becomes a library.
add_executable(helix_test_convert library_convert_test.cpp)
target_include_directories(helix_test_convert PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../library)
target_link_libraries(helix_test_convert PRIVATE helix_convert GTest::gtest_main helix_warnings)
gtest_discover_tests(helix_test_convert TEST_PREFIX "convert.")
