# The sample registry's one verb. samples/registry.cmake calls it once per sample:
#
#   lit_sample(NN id "Title" "Lecture slide")
#
# and it creates the executable bin/NN_id from samples/NN_id/NN_id.cpp; its test program from
# tests/samples/NN_id_test.cpp (which must exist) and the checks every sample gets, run as one
# ctest test NN_id; and its line in the registry file the docs index is generated from.

set_property(GLOBAL PROPERTY LIT_REGISTRY "")

function(lit_sample number id title slide)
    set(name ${number}_${id})
    set(dir ${PROJECT_SOURCE_DIR}/samples/${name})
    if(NOT EXISTS ${dir}/${name}.cpp)
        message(FATAL_ERROR "registry: ${dir}/${name}.cpp does not exist")
    endif()
    # The registry line, compiled into the executable as lit::kThisSample (sample_info.hpp).
    # Not as macros: the samples share one precompiled header, which needs the same definitions.
    set(info ${CMAKE_BINARY_DIR}/sample_info/${name}.cpp)
    set(fields "")
    foreach(field name title slide)
        string(REPLACE "\\" "\\\\" value "${${field}}")
        string(REPLACE "\"" "\\\"" value "${value}")
        string(REPLACE "\n" "\\n" value "${value}")
        string(APPEND fields "\"${value}\", ")
    endforeach()
    string(REGEX REPLACE ", $" "" fields "${fields}")
    file(CONFIGURE OUTPUT ${info} CONTENT "// Written by lit_sample() (cmake/LitSample.cmake).
#include \"sample_info.hpp\"

const lit::SampleInfo lit::kThisSample{@fields@};
" @ONLY)
    add_executable(${name} ${dir}/${name}.cpp ${info})
    set_source_files_properties(${info} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    target_include_directories(${name} PRIVATE ${dir})
    target_link_libraries(${name} PRIVATE lit_framework)
    # The framework's headers, precompiled once with the first sample and reused by the others:
    # parsing them was most of what a sample's own file cost to compile.
    get_property(pch_owner GLOBAL PROPERTY LIT_SAMPLE_PCH_OWNER)
    if(pch_owner)
        target_precompile_headers(${name} REUSE_FROM ${pch_owner})
    else()
        target_precompile_headers(${name} PRIVATE ${PROJECT_SOURCE_DIR}/framework/app.hpp
            ${PROJECT_SOURCE_DIR}/framework/lighting.hpp)
        set_property(GLOBAL PROPERTY LIT_SAMPLE_PCH_OWNER ${name})
    endif()
    add_dependencies(${name} shaders asset_files)
    # Every sample runs in the window tests, and may have pictures in the docs.
    foreach(consumer window_test docs_images_test docs_images)
        if(TARGET ${consumer})
            add_dependencies(${consumer} ${name})
        endif()
    endforeach()

    set(test_source ${PROJECT_SOURCE_DIR}/tests/samples/${name}_test.cpp)
    if(LIT_BUILD_TESTS AND NOT EXISTS ${test_source})
        message(FATAL_ERROR "registry: ${test_source} does not exist: every sample has tests")
    endif()
    if(LIT_BUILD_TESTS)
        set(under_test ${CMAKE_BINARY_DIR}/sample_info/${name}_test.cpp)
        file(CONFIGURE OUTPUT ${under_test} CONTENT "// Written by lit_sample() (cmake/LitSample.cmake).
namespace lit::test {
extern const char* const kSampleUnderTest;
const char* const kSampleUnderTest = \"${name}\";
} // namespace lit::test
")
        add_executable(${name}_test ${test_source} ${under_test})
        set_source_files_properties(${under_test} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
        set_target_properties(${name}_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
        target_include_directories(${name}_test PRIVATE ${dir})
        target_link_libraries(${name}_test PRIVATE lit_oracle lit_sample_checks GTest::gtest_main)
        lit_reuse_test_pch(${name}_test)
        target_compile_definitions(${name}_test PRIVATE LIT_SAMPLE_ID="${name}"
            LIT_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
        add_dependencies(${name}_test ${name})
        # One ctest test for the whole file: its frames are rendered by one sample process
        # (the harness's --batch), which a ctest process per test would start again each time.
        add_test(NAME ${name} COMMAND ${name}_test)
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "${LIT_TEST_ENVIRONMENT}"
            LABELS "sample")
    endif()

    string(JSON entry SET "{}" number "\"${number}\"")
    string(JSON entry SET "${entry}" id "\"${name}\"")
    string(JSON entry SET "${entry}" title "\"${title}\"")
    string(JSON entry SET "${entry}" slide "\"${slide}\"")
    set_property(GLOBAL APPEND PROPERTY LIT_REGISTRY "${entry}")
endfunction()

# <build dir>/registry.json: the samples in registry order, for the docs generator.
function(lit_write_registry)
    get_property(entries GLOBAL PROPERTY LIT_REGISTRY)
    list(JOIN entries ",\n  " body)
    file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/registry.json CONTENT "[\n  ${body}\n]\n")
endfunction()
