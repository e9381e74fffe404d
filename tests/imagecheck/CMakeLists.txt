# Image comparison helpers for the frame tests. The parent project provides
# find_package(GTest REQUIRED) and enable_testing(); files are read and written through the
# framework (lit::read_image, lit::write_image).

add_library(lit_imagecheck STATIC imagecheck.cpp imagecheck.hpp)
target_include_directories(lit_imagecheck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lit_imagecheck PUBLIC lit_framework)
target_compile_features(lit_imagecheck PUBLIC cxx_std_20)

add_executable(imagecheck_test imagecheck_test.cpp)
target_link_libraries(imagecheck_test PRIVATE lit_imagecheck GTest::gtest_main)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(lit_imagecheck PRIVATE -Wall -Wextra)
    target_compile_options(imagecheck_test PRIVATE -Wall -Wextra)
endif()

include(GoogleTest)
# One process for the whole binary: its cases take milliseconds, loading OpenImageIO does not.
add_test(NAME imagecheck_test COMMAND imagecheck_test)
