# The harness: image checks, the CPU ray caster, and running samples as a user would.

# Tests run on Mesa's lavapipe when it is installed: its frames are bit-identical across runs
# and thread counts, and selecting the driver directly skips probing every installed ICD.
set(LIT_TEST_DRIVER "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" CACHE FILEPATH
    "Vulkan ICD manifest the tests run on (empty: the loader's choice)")
set(LIT_TEST_ENVIRONMENT "")
if(LIT_TEST_DRIVER AND EXISTS "${LIT_TEST_DRIVER}")
    set(LIT_TEST_ENVIRONMENT "VK_DRIVER_FILES=${LIT_TEST_DRIVER}")
endif()
set(LIT_TEST_ENVIRONMENT "${LIT_TEST_ENVIRONMENT}" PARENT_SCOPE)

# Test executables live in <build dir>/tests; bin/ holds only the samples.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

add_subdirectory(imagecheck)

add_library(lit_harness STATIC harness/harness.cpp harness/raycast.cpp)
target_include_directories(lit_harness PUBLIC harness)
target_link_libraries(lit_harness PUBLIC lit_imagecheck lit_framework GTest::gtest)
target_compile_definitions(lit_harness PRIVATE
    LIT_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    LIT_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/test-output")

# The CPU reference of the lighting samples (04 onwards), linked into every sample test.
add_library(lit_oracle STATIC oracle/oracle.cpp)
target_include_directories(lit_oracle PUBLIC oracle)
target_link_libraries(lit_oracle PUBLIC lit_harness)

# Pure CPU and milliseconds in all: one ctest test, so the suite pays one process start for it.
add_executable(oracle_test oracle/oracle_test.cpp)
target_link_libraries(oracle_test PRIVATE lit_oracle GTest::gtest_main)
add_test(NAME oracle_test COMMAND oracle_test)

add_executable(harness_test harness/harness_test.cpp)
target_link_libraries(harness_test PRIVATE lit_harness GTest::gtest_main)
gtest_discover_tests(harness_test DISCOVERY_MODE PRE_TEST)

add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE lit_harness GTest::gtest_main)
add_dependencies(cli_test 01_unlit 03_smooth_shading)
gtest_discover_tests(cli_test DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "${LIT_TEST_ENVIRONMENT}")

# Formatting is part of the suite: an unformatted file fails `ctest` (and so CI).
find_program(LIT_CLANG_FORMAT clang-format)
if(LIT_CLANG_FORMAT)
    file(GLOB_RECURSE lit_formatted CONFIGURE_DEPENDS
        ${PROJECT_SOURCE_DIR}/framework/*.cpp ${PROJECT_SOURCE_DIR}/framework/*.hpp
        ${PROJECT_SOURCE_DIR}/samples/*.cpp ${PROJECT_SOURCE_DIR}/samples/*.hpp
        ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
        ${PROJECT_SOURCE_DIR}/assets/*.cpp ${PROJECT_SOURCE_DIR}/assets/*.hpp
        ${PROJECT_SOURCE_DIR}/shaders/common/*.h)
    add_test(NAME clang_format
        COMMAND ${LIT_CLANG_FORMAT} --dry-run --Werror ${lit_formatted}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
    message(WARNING "clang-format not found: the formatting test is skipped")
endif()

add_executable(window_test window_test.cpp)
target_link_libraries(window_test PRIVATE lit_harness GTest::gtest_main)
add_dependencies(window_test 01_unlit 02_flat_shading 03_smooth_shading)
gtest_discover_tests(window_test DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "${LIT_TEST_ENVIRONMENT}" LABELS "window")
