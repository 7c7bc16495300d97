include(GoogleTest)

add_library(helix_test_support STATIC support/process.cpp)
target_include_directories(helix_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(helix_test_support PRIVATE helix_warnings)

# Counting global operator new, linked as an object so the replacement is always in the binary.
add_library(helix_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(helix_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(helix_allocation_counter PRIVATE helix_warnings)

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(bench)

add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/deploy/check-format.sh)

# The rules of the house (docs/architecture.md): libcore pure and layered, DDS in one place;
# and a self-test that the checker rejects a tree that breaks each rule.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME house_rules COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/rules/check_house_rules.py)
add_test(NAME house_rules_selftest
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/rules/test_house_rules.py)
