include(GoogleTest)

add_library(helix_test_support STATIC support/process.cpp)
target_include_directories(helix_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(helix_test_support PRIVATE helix_warnings)

# Counting global operator new, linked as an object so the replacement is always in the binary.
add_library(helix_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(helix_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(helix_allocation_counter PRIVATE helix_warnings)

# A solved trim as the model and simulator tests use it (support/trim_point.hpp).
add_library(helix_test_trim INTERFACE)
target_include_directories(helix_test_trim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(helix_test_trim INTERFACE helix_primitives)

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(bench)
if(HELIX_FUZZ)
  add_subdirectory(fuzz)
endif()

add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/deploy/check-format.sh)
# clang-tidy with .clang-tidy's checks on libcore and services, from this build's compile
# commands; a skip where clang-tidy is not installed (-DHELIX_CLANG_TIDY=OFF leaves it out).
option(HELIX_CLANG_TIDY "Register the clang_tidy test" ON)
if(HELIX_CLANG_TIDY)
  add_test(NAME clang_tidy COMMAND ${PROJECT_SOURCE_DIR}/deploy/check-tidy.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(clang_tidy PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 2400)
endif()

# The rules of the house (docs/architecture.md): libcore pure and layered, DDS in one place;
# and a self-test that the checker rejects a tree that breaks each rule.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME house_rules COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/rules/check_house_rules.py)
add_test(NAME house_rules_selftest
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/rules/test_house_rules.py)
