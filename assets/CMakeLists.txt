# The asset generator. `cmake --build --preset default --target assets` rewrites assets/ from it;
# the test assets_current fails when the committed files are not what it writes.
add_executable(lit_assets generate.cpp)
set_target_properties(lit_assets PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
target_include_directories(lit_assets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lit_assets PRIVATE lit_framework)

add_custom_target(assets
    COMMAND lit_assets ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Writing assets/textures, assets/meshes and assets/models")
if(LIT_BUILD_TESTS)
    add_test(NAME assets_current COMMAND lit_assets --check ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# Samples find their assets in <build dir>/assets, beside bin/, so a build runs from anywhere.
file(GLOB_RECURSE lit_asset_files CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/textures/* ${CMAKE_CURRENT_SOURCE_DIR}/meshes/*
    ${CMAKE_CURRENT_SOURCE_DIR}/models/*)
set(lit_asset_copies)
foreach(file IN LISTS lit_asset_files)
    file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${file})
    set(copy ${CMAKE_BINARY_DIR}/assets/${relative})
    add_custom_command(OUTPUT ${copy}
        COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${copy}
        DEPENDS ${file} VERBATIM)
    list(APPEND lit_asset_copies ${copy})
endforeach()
add_custom_target(asset_files ALL DEPENDS ${lit_asset_copies})
