# Compiles every shaders/*.vert|frag|comp to <build dir>/shaders/<name>.spv with glslangValidator.
# Its depfile lists each #include, so editing shaders/common/x.glsl rebuilds exactly the shaders
# that include it. A compile error fails the build with glslang's file:line message.

function(lit_add_shaders)
    file(GLOB sources CONFIGURE_DEPENDS
        ${PROJECT_SOURCE_DIR}/shaders/*.vert
        ${PROJECT_SOURCE_DIR}/shaders/*.frag
        ${PROJECT_SOURCE_DIR}/shaders/*.comp)
    set(outputs)
    foreach(source IN LISTS sources)
        get_filename_component(name ${source} NAME)
        set(spv ${LIT_SHADER_OUTPUT_DIR}/${name}.spv)
        add_custom_command(
            OUTPUT ${spv}
            COMMAND Vulkan::glslangValidator --quiet --target-env vulkan1.3
                    -I${PROJECT_SOURCE_DIR}/shaders/common
                    --depfile ${spv}.d -o ${spv} ${source}
            DEPENDS ${source}
            DEPFILE ${spv}.d
            COMMENT "Compiling shader ${name}"
            VERBATIM)
        list(APPEND outputs ${spv})
    endforeach()
    file(MAKE_DIRECTORY ${LIT_SHADER_OUTPUT_DIR})
    add_custom_target(shaders ALL DEPENDS ${outputs})
endfunction()
