# Image comparison helpers for the frame tests. The parent project provides
# find_package(OpenImageIO CONFIG REQUIRED), find_package(GTest REQUIRED) and enable_testing().

add_library(lit_imagecheck STATIC imagecheck.cpp imagecheck.hpp)
target_include_directories(lit_imagecheck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lit_imagecheck PRIVATE OpenImageIO::OpenImageIO)
target_compile_features(lit_imagecheck PUBLIC cxx_std_20)

add_executable(imagecheck_test imagecheck_test.cpp)
# OIIO is linked directly only to write 1- and 3-channel fixtures for load_png.
target_link_libraries(imagecheck_test PRIVATE lit_imagecheck OpenImageIO::OpenImageIO GTest::gtest_main)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(lit_imagecheck PRIVATE -Wall -Wextra)
    target_compile_options(imagecheck_test PRIVATE -Wall -Wextra)
endif()

include(GoogleTest)
gtest_discover_tests(imagecheck_test)
