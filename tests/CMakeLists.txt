# tests/<module>/<file>_test.cpp mirror src/<module>/<file>
include(GoogleTest)
set(SWARMNAV_TEST_ENV "SWARMNAV_BIN=$<TARGET_FILE:swarmnav>;SWARMNAV_WORLDS=${SWARMNAV_WORLDS_DIR}")
function(swarmnav_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE swarmnav::experiment GTest::gtest_main swarmnav_warnings)
  target_compile_definitions(${name} PRIVATE SWARMNAV_WORLDS_DIR="${SWARMNAV_WORLDS_DIR}")
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${SWARMNAV_TEST_ENV}" DISCOVERY_TIMEOUT 60)
endfunction()
