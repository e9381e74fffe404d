# Dear ImGui, for the window's parameter overlay: the core from Debian's libimgui-dev (a static
# library with a pkg-config file), and the GLFW and Vulkan backends compiled here from the
# sources the package ships as examples (decompressed into the build tree when gzipped).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(LIT_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "Directory holding imgui_impl_glfw.cpp and imgui_impl_vulkan.cpp (Debian's libimgui-dev)")
set(lit_imgui_sources "")
foreach(backend imgui_impl_glfw imgui_impl_vulkan)
    set(source ${LIT_IMGUI_BACKENDS}/${backend}.cpp)
    if(NOT EXISTS ${source} AND EXISTS ${source}.gz)
        set(unpacked ${CMAKE_CURRENT_BINARY_DIR}/imgui/${backend}.cpp)
        file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/imgui)
        execute_process(COMMAND gzip -dc ${source}.gz OUTPUT_FILE ${unpacked}
            RESULT_VARIABLE unpack_result)
        if(NOT unpack_result EQUAL 0)
            message(FATAL_ERROR "cannot decompress ${source}.gz")
        endif()
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source}.gz)
        set(source ${unpacked})
    endif()
    if(NOT EXISTS ${source})
        message(FATAL_ERROR "${backend}.cpp not found in ${LIT_IMGUI_BACKENDS} "
                            "(Debian: apt-get install libimgui-dev)")
    endif()
    list(APPEND lit_imgui_sources ${source})
endforeach()
add_library(lit_imgui_backends STATIC ${lit_imgui_sources})
target_include_directories(lit_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(lit_imgui_backends PUBLIC PkgConfig::IMGUI glfw Vulkan::Vulkan)
# Vendor code, compiled as shipped: its warnings are not ours to fix.
target_compile_options(lit_imgui_backends PRIVATE -w)

add_library(lit_framework STATIC
    app.cpp
    camera.cpp
    context.cpp
    descriptors.cpp
    gltf.cpp
    image_io.cpp
    key_queue.cpp
    lighting.cpp
    mesh.cpp
    normal_map.cpp
    overlay.cpp
    params.cpp
    paths.cpp
    pipeline.cpp
    resources.cpp
    script.cpp
    texture.cpp
    window.cpp)
target_include_directories(lit_framework PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/shaders/common)
# stb_image (Debian's libstb) decodes PNG textures, and zlib deflates the PNGs the samples write,
# without loading OpenImageIO: image_io.cpp.
find_library(LIT_STB_LIBRARY stb REQUIRED)
find_path(LIT_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
target_include_directories(lit_framework PRIVATE ${LIT_STB_INCLUDE_DIR})
target_link_libraries(lit_framework
    PUBLIC Vulkan::Vulkan glm::glm
    PRIVATE glfw TinyGLTF::TinyGLTF lit_imgui_backends ${LIT_STB_LIBRARY} ZLIB::ZLIB X11::X11
            ${CMAKE_DL_LIBS})
add_dependencies(lit_framework lit_oiio)

# OpenImageIO lives in a module loaded on first use: see oiio_module.cpp.
add_library(lit_oiio MODULE oiio_module.cpp)
set_target_properties(lit_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_link_libraries(lit_oiio PRIVATE OpenImageIO::OpenImageIO)
target_compile_options(lit_oiio PRIVATE -Wall -Wextra)
# Vulkan's clip-space depth is [0, 1], not OpenGL's [-1, 1].
target_compile_definitions(lit_framework PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
# Vulkan structs are filled with designated initializers on purpose: what is not named is zero.
target_compile_options(lit_framework PUBLIC -Wall -Wextra -Wno-missing-field-initializers)
