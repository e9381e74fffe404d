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

add_subdirectory(imagecheck)

add_library(lit_harness STATIC harness/harness.cpp harness/raycast.cpp)
target_include_directories(lit_harness PUBLIC harness)
target_link_libraries(lit_harness PUBLIC lit_imagecheck lit_framework GTest::gtest)
target_compile_definitions(lit_harness PRIVATE
    LIT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    LIT_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/test-output")

add_executable(harness_test harness/harness_test.cpp)
target_link_libraries(harness_test PRIVATE lit_harness GTest::gtest_main)
gtest_discover_tests(harness_test DISCOVERY_MODE PRE_TEST)
