cmake_minimum_required(VERSION 3.25)
project(lit
    VERSION 0.1.0
    DESCRIPTION "Approaching Photorealism in Vulkan: a lighting sample suite"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Every sample lands in <build dir>/bin and finds its shaders in <build dir>/shaders.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(LIT_SHADER_OUTPUT_DIR ${CMAKE_BINARY_DIR}/shaders)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
# All from Debian 12 packages (see .ci/install-deps); nothing is vendored or downloaded.
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO 2.4 MODULE REQUIRED)
find_package(TinyGLTF REQUIRED)

option(LIT_BUILD_TESTS "Build the test suite" ON)
if(LIT_BUILD_TESTS)
    find_package(GTest REQUIRED)
    enable_testing()
    include(GoogleTest)
endif()

include(cmake/LitShaders.cmake)
include(cmake/LitSample.cmake)

add_subdirectory(framework)
add_subdirectory(assets tools/asset-generator) # binary dir apart from <build>/assets
lit_add_shaders()
if(LIT_BUILD_TESTS)
    add_subdirectory(tests)
endif()
include(samples/registry.cmake)
lit_write_registry()

# docs/index.md is generated from the registry; `docs_index` rewrites it, and a test fails when
# the committed one is out of date.
add_custom_target(docs_index
    COMMAND ${CMAKE_COMMAND} -DREGISTRY=${CMAKE_BINARY_DIR}/registry.json
            -DOUTPUT=${PROJECT_SOURCE_DIR}/docs/index.md -P ${PROJECT_SOURCE_DIR}/cmake/LitDocsIndex.cmake
    COMMENT "Writing docs/index.md from the sample registry")
if(LIT_BUILD_TESTS)
    add_test(NAME docs_index_current
        COMMAND ${CMAKE_COMMAND} -DREGISTRY=${CMAKE_BINARY_DIR}/registry.json
                -DOUTPUT=${PROJECT_SOURCE_DIR}/docs/index.md -DCHECK=ON
                -P ${PROJECT_SOURCE_DIR}/cmake/LitDocsIndex.cmake)
endif()
