add_library(lit_framework STATIC
    app.cpp
    camera.cpp
    context.cpp
    descriptors.cpp
    image_io.cpp
    lighting.cpp
    mesh.cpp
    params.cpp
    pipeline.cpp
    resources.cpp
    window.cpp)
target_include_directories(lit_framework PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/shaders/common)
target_link_libraries(lit_framework
    PUBLIC Vulkan::Vulkan glm::glm
    PRIVATE glfw OpenImageIO::OpenImageIO)
# Vulkan's clip-space depth is [0, 1], not OpenGL's [-1, 1].
target_compile_definitions(lit_framework PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
# Vulkan structs are filled with designated initializers on purpose: what is not named is zero.
target_compile_options(lit_framework PUBLIC -Wall -Wextra -Wno-missing-field-initializers)
