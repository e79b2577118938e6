# One GoogleTest binary; every test_*.cpp in this folder joins it.
file(GLOB BRDFGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(brdfgen_tests ${BRDFGEN_TEST_SOURCES})
target_link_libraries(brdfgen_tests PRIVATE brdfgen_conformance GTest::gtest GTest::gtest_main)
target_compile_definitions(brdfgen_tests PRIVATE
  BRDFGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BRDFGEN_GOLDEN_DIR="${BRDFGEN_GOLDEN_DIR}"
  BRDFGEN_CLI="$<TARGET_FILE:brdfgen>")
include(GoogleTest)
gtest_discover_tests(brdfgen_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1200)
