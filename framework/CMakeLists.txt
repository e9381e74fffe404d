add_library(lit_framework STATIC
    app.cpp
    camera.cpp
    context.cpp
    descriptors.cpp
    gltf.cpp
    image_io.cpp
    mesh.cpp
    params.cpp
    paths.cpp
    pipeline.cpp
    resources.cpp
    texture.cpp
    window.cpp)
target_include_directories(lit_framework PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/shaders/common)
target_link_libraries(lit_framework
    PUBLIC Vulkan::Vulkan glm::glm
    PRIVATE glfw TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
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
