find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE RACEWAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(raceway_tests ${RACEWAY_TEST_SOURCES})
target_compile_options(raceway_tests PRIVATE ${RACEWAY_WARNINGS})
target_include_directories(raceway_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raceway_tests PRIVATE raceway GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
# CLI tests run the real executable and read its JSON; data tests find ../shared/data.
add_dependencies(raceway_tests raceway_cli)
target_compile_definitions(raceway_tests PRIVATE
  RACEWAY_CLI_PATH="$<TARGET_FILE:raceway_cli>"
  RACEWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(raceway_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The one-way house of DESIGN.md §1/§6 (layers include only lower ones; toml++ only in config/).
find_program(RACEWAY_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(RACEWAY_PYTHON3)
  add_test(NAME Layering.OneWayHouse
           COMMAND ${RACEWAY_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_layering.py ${PROJECT_SOURCE_DIR})
endif()
