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
# RelWithDebInfo (the default preset) keeps line tables only: backtraces and profiles name
# functions and lines, and a clean build takes a fifth less than with full -g. The debug preset
# has full debug information, for stepping through a sample with its variables.
add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
# gold, which binutils ships beside the default linker, links the suite's fifty executables in
# half the time (a sample test 0.27 -> 0.14 s).
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=gold LIT_HAVE_GOLD)
if(LIT_HAVE_GOLD)
    add_link_options(-fuse-ld=gold)
endif()
# Ninja runs the core count + 2 jobs unless told otherwise. These compiles are heavy (each test
# file loads a precompiled header of over 100 MB), and jobs beyond the cores only compete for
# them: on 2 cores a clean build took 158 s with 4 jobs and 134 s with 2.
cmake_host_system_information(RESULT lit_cores QUERY NUMBER_OF_LOGICAL_CORES)
set_property(GLOBAL APPEND PROPERTY JOB_POOLS lit_cores=${lit_cores})
set(CMAKE_JOB_POOL_COMPILE lit_cores)
set(CMAKE_JOB_POOL_LINK lit_cores)
set(CMAKE_JOB_POOL_PRECOMPILE_HEADER lit_cores)

# Every sample lands in <build dir>/bin and finds its shaders in <build dir>/shaders.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(LIT_SHADER_OUTPUT_DIR ${CMAKE_BINARY_DIR}/shaders)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
# All from Debian 12 packages (see .ci/install-deps); nothing is vendored or downloaded.
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glfw3 3.3 REQUIRED)
find_package(X11 REQUIRED) # the window's X error handlers; GLFW draws its windows with Xlib
find_package(glm REQUIRED)
find_package(OpenImageIO 2.4 MODULE REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(ZLIB REQUIRED)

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
# Tests, and the docs pictures, run on Mesa's lavapipe when it is installed: its frames are
# bit-identical across runs and thread counts, and selecting the driver directly skips probing
# every installed ICD. The test presets also set NODEVICE_SELECT=1 (CMakePresets.json): Mesa's
# device-selection layer, an implicit layer that only orders the devices found, is one library
# less per sample process; and GLIBC_TUNABLES=glibc.malloc.hugetlb=1: malloc's heap in
# transparent huge pages, a third fewer page faults per process (on this VM a fault is ~10 us,
# and faults were half its start).
set(LIT_TEST_DRIVER "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" CACHE FILEPATH
    "Vulkan ICD manifest the tests and docs pictures run on (empty: the loader's choice)")
set(LIT_TEST_ENVIRONMENT "")
if(LIT_TEST_DRIVER AND EXISTS "${LIT_TEST_DRIVER}")
    set(LIT_TEST_ENVIRONMENT "VK_DRIVER_FILES=${LIT_TEST_DRIVER}")
endif()
if(LIT_BUILD_TESTS)
    add_subdirectory(tests)
endif()
# The course in docs/ (see docs/build_docs.py). docs/index.md is generated from the registry and
# docs/NN_name.md from docs/pages/NN_name.md, whose code comes from tagged regions of the
# sources; docs/images/ holds pictures the samples render, as docs/images.txt lists them. Each
# target below rewrites its part; a test fails when the committed part is out of date.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LIT_BUILD_DOCS ${PROJECT_SOURCE_DIR}/docs/build_docs.py)
add_custom_target(docs_index
    COMMAND ${CMAKE_COMMAND} -DREGISTRY=${CMAKE_BINARY_DIR}/registry.json
            -DOUTPUT=${PROJECT_SOURCE_DIR}/docs/index.md -DPAGES=${PROJECT_SOURCE_DIR}/docs/pages
            -DREADME=${PROJECT_SOURCE_DIR}/README.md -P ${PROJECT_SOURCE_DIR}/cmake/LitDocsIndex.cmake
    COMMENT "Writing docs/index.md and the README's table of samples from the sample registry")
add_custom_target(docs_pages
    COMMAND ${Python3_EXECUTABLE} ${LIT_BUILD_DOCS} pages
    COMMENT "Expanding docs/pages/*.md into docs/")
# Headless on the test driver (lavapipe), so the pictures are the ones the tests re-render.
add_custom_target(docs_images
    COMMAND ${CMAKE_COMMAND} -E env ${LIT_TEST_ENVIRONMENT}
            ${Python3_EXECUTABLE} ${LIT_BUILD_DOCS} images --bin ${CMAKE_BINARY_DIR}/bin
    COMMENT "Rendering the pictures docs/images.txt lists into docs/images/")
# The site, with mkdocs and mkdocs-material, into <build dir>/docs/site.
add_custom_target(docs
    COMMAND ${Python3_EXECUTABLE} ${LIT_BUILD_DOCS} site --out ${CMAKE_BINARY_DIR}/docs
    COMMENT "Building the docs site into ${CMAKE_BINARY_DIR}/docs/site")
if(LIT_BUILD_TESTS)
    add_test(NAME docs_index_current
        COMMAND ${CMAKE_COMMAND} -DREGISTRY=${CMAKE_BINARY_DIR}/registry.json
                -DOUTPUT=${PROJECT_SOURCE_DIR}/docs/index.md -DPAGES=${PROJECT_SOURCE_DIR}/docs/pages
                -DREADME=${PROJECT_SOURCE_DIR}/README.md -DCHECK=ON
                -P ${PROJECT_SOURCE_DIR}/cmake/LitDocsIndex.cmake)
    add_test(NAME docs_pages_current COMMAND ${Python3_EXECUTABLE} ${LIT_BUILD_DOCS} pages --check)
    add_test(NAME docs_images_referenced COMMAND ${Python3_EXECUTABLE} ${LIT_BUILD_DOCS} check-images)
    # Builds the site in its own directory (77: mkdocs is not installed), for docs_browser.
    add_test(NAME docs_site
        COMMAND ${Python3_EXECUTABLE} ${LIT_BUILD_DOCS} site --out ${CMAKE_BINARY_DIR}/docs-test
                --skip-without-mkdocs)
    add_test(NAME docs_browser
        COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/docs/browser_test.py
                ${CMAKE_BINARY_DIR}/docs-test/site ${CMAKE_BINARY_DIR}/test-output/docs)
    # COST: started early, so the browser test (a few seconds of Chromium) is not the tail.
    set_tests_properties(docs_site PROPERTIES FIXTURES_SETUP docs_site SKIP_RETURN_CODE 77
        LABELS "docs" COST 25)
    # Chromium runs none of the suite's code, and the asan preset's preloaded library breaks it.
    set_tests_properties(docs_browser PROPERTIES FIXTURES_REQUIRED docs_site SKIP_RETURN_CODE 77
        ENVIRONMENT_MODIFICATION "LD_PRELOAD=unset:" LABELS "docs" TIMEOUT 120 COST 20)
    set_tests_properties(docs_index_current docs_pages_current docs_images_referenced
        PROPERTIES LABELS "docs")
endif()

include(samples/registry.cmake)
lit_write_registry()
