# The harness: image checks, the CPU ray caster, and running samples as a user would.

# Test executables live in <build dir>/tests; bin/ holds only the samples.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

add_subdirectory(imagecheck)

add_library(lit_harness STATIC harness/harness.cpp harness/raycast.cpp)
target_include_directories(lit_harness PUBLIC harness)
target_link_libraries(lit_harness PUBLIC lit_imagecheck lit_framework GTest::gtest)
target_compile_definitions(lit_harness PRIVATE
    LIT_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    LIT_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/test-output")
target_compile_definitions(lit_harness PUBLIC
    LIT_BEST_PRACTICES_ALLOWED="${CMAKE_CURRENT_SOURCE_DIR}/best_practices_allowed.txt")

# The CPU reference of the lighting samples (04 onwards), linked into every sample test.
add_library(lit_oracle STATIC oracle/oracle.cpp oracle/cpu_texture.cpp)
target_include_directories(lit_oracle PUBLIC oracle)
target_link_libraries(lit_oracle PUBLIC lit_harness)

# Pure CPU and milliseconds in all: one ctest test, so the suite pays one process start for it.
add_executable(oracle_test oracle/oracle_test.cpp)
target_link_libraries(oracle_test PRIVATE lit_oracle GTest::gtest_main)
# One precompiled header, built here and reused by the test executables that link the harness
# (lit_reuse_test_pch, called for them below and by lit_sample() for the sample tests):
# parsing GoogleTest, the harness and the oracle was about half of what each test file cost.
target_precompile_headers(oracle_test PRIVATE <gtest/gtest.h>
    ${CMAKE_CURRENT_SOURCE_DIR}/harness/harness.hpp ${CMAKE_CURRENT_SOURCE_DIR}/oracle/oracle.hpp)
# The test files themselves compile at -O1 (the harness, the oracle and the framework keep -O2):
# a clean build takes a twentieth less and the suite runs as fast. Not -O0: the optimised
# harness would then call the test files' unoptimised glm instances (a shadow test, 3 s -> 24 s).
function(lit_reuse_test_pch target)
    target_precompile_headers(${target} REUSE_FROM oracle_test)
    target_compile_options(${target} PRIVATE $<$<CONFIG:RelWithDebInfo>:-O1>)
endfunction()
target_compile_options(oracle_test PRIVATE $<$<CONFIG:RelWithDebInfo>:-O1>)
add_test(NAME oracle_test COMMAND oracle_test)

add_executable(harness_test harness/harness_test.cpp)
target_link_libraries(harness_test PRIVATE lit_harness GTest::gtest_main)
add_test(NAME harness_test COMMAND harness_test) # fast unit tests: one process

add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE lit_harness GTest::gtest_main)
add_dependencies(cli_test 01_unlit 03_smooth_shading)
gtest_discover_tests(cli_test DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "${LIT_TEST_ENVIRONMENT}")

add_executable(params_test params_test.cpp)
target_link_libraries(params_test PRIVATE lit_harness GTest::gtest_main)
gtest_discover_tests(params_test DISCOVERY_MODE PRE_TEST)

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

add_executable(validation_test validation_test.cpp)
target_link_libraries(validation_test PRIVATE lit_harness GTest::gtest_main)
gtest_discover_tests(validation_test DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "${LIT_TEST_ENVIRONMENT}")

# The window tests run every sample in the registry (lit_sample() adds each as a dependency)
# under Xvfb; xclose stands in for a window manager's close button. The program runs as a few
# ctest tests, each a GoogleTest shard with an X server of its own: a ctest test per test would
# start the program, and its server, for each one.
add_executable(xclose xclose.cpp)
target_link_libraries(xclose PRIVATE X11::X11)
add_executable(window_test window_test.cpp)
target_link_libraries(window_test PRIVATE lit_harness GTest::gtest_main)
target_compile_definitions(window_test PRIVATE
    LIT_REGISTRY_FILE="${CMAKE_BINARY_DIR}/registry.json"
    LIT_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    LIT_XCLOSE="$<TARGET_FILE:xclose>")
add_dependencies(window_test xclose)
set(LIT_WINDOW_SHARDS 3)
math(EXPR last_shard "${LIT_WINDOW_SHARDS} - 1")
foreach(shard RANGE ${last_shard})
    add_test(NAME window_test.${shard} COMMAND window_test)
    set_tests_properties(window_test.${shard} PROPERTIES
        ENVIRONMENT "${LIT_TEST_ENVIRONMENT};GTEST_TOTAL_SHARDS=${LIT_WINDOW_SHARDS};GTEST_SHARD_INDEX=${shard}"
        LABELS "window" COST 10)
endforeach()

add_executable(loaders_test loaders_test.cpp)
target_link_libraries(loaders_test PRIVATE lit_harness ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(loaders_test PRIVATE
    LIT_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
    LIT_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_test(NAME loaders_test COMMAND loaders_test)

add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE lit_harness GTest::gtest_main)
add_dependencies(soak_test 21_gltf_model)
add_test(NAME soak_test COMMAND soak_test)
# COST: ctest starts the costliest tests first; without it a fresh build directory (CI's) has
# no timing history, and a long test started last is a tail the other job cannot share.
# Under the asan preset, freed memory waits in ASan's quarantine, so resident memory would grow
# by design; without a quarantine the soak measures the suite again (elsewhere it changes nothing).
# The presets' huge pages for malloc stay: resident memory then moves in steps of 2 MiB, which
# land in one tenth of the run, and the test takes the median tenth.
set_tests_properties(soak_test PROPERTIES ENVIRONMENT "${LIT_TEST_ENVIRONMENT}" LABELS "soak"
    ENVIRONMENT_MODIFICATION
        "ASAN_OPTIONS=string_append::quarantine_size_mb=0:thread_local_quarantine_size_kb=0"
    TIMEOUT 600 COST 15)

# For the asan preset (see tests/sanitizer/no_dlclose.cpp).
add_library(lit_no_dlclose SHARED sanitizer/no_dlclose.cpp)
set_target_properties(lit_no_dlclose PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# docs/images.txt names samples that exist; each picture is checked against a fresh render by its
# sample's test program (lit_sample_checks below).
add_executable(docs_images_test docs/docs_images_test.cpp)
target_link_libraries(docs_images_test PRIVATE lit_harness GTest::gtest_main)
target_include_directories(docs_images_test PRIVATE docs)
target_compile_definitions(docs_images_test PRIVATE LIT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
add_test(NAME docs_images_listed COMMAND docs_images_test)
set_tests_properties(docs_images_listed PROPERTIES LABELS "docs")

# Checks every sample's test program makes (its docs pictures, best practices), compiled once and
# linked into each (lit_sample()): they render through the program's batch sample, which a
# program of their own would start again.
# The sample is lit::test::kSampleUnderTest, defined in a file lit_sample() writes.
add_library(lit_sample_checks OBJECT samples/every_sample_test.cpp)
target_include_directories(lit_sample_checks PRIVATE docs)
target_link_libraries(lit_sample_checks PRIVATE lit_harness)
target_compile_definitions(lit_sample_checks PRIVATE LIT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

# Every test program reuses the header, so those that only test the framework link the harness
# too, for the include paths it needs: parsing GoogleTest alone cost each of them 1-2 s.
target_link_libraries(imagecheck_test PRIVATE lit_harness)
foreach(test harness_test cli_test window_test soak_test docs_images_test lit_sample_checks
        params_test validation_test loaders_test imagecheck_test)
    lit_reuse_test_pch(${test})
endforeach()
