# The sample registry: one line per sample, in course order. It drives the executables, their
# ctest tests, the docs index and the README's table of samples. Numbers are stable once
# published.
#
#          number  id                title                         lecture slide
lit_sample(01      unlit             "Without Lighting or Color"   "Without Lighting or Color / So Ugly")
lit_sample(02      flat_shading      "Flat Shading"                "Flat Shading")
lit_sample(03      smooth_shading    "Smooth Shading"              "Smooth Shading")
lit_sample(04      lighting_components "Lighting 101"                "Lighting 101")
lit_sample(05      ambient           "Ambient Term"                "Ambient Term")
lit_sample(06      diffuse           "Diffuse Term"                "Diffuse Term")
lit_sample(07      attenuation       "Attenuation"                 "Attenuation")
lit_sample(08      ambient_diffuse   "Putting It All Together"     "Putting It All Together")
lit_sample(09      specular          "Specular Term"               "Specular Term")
lit_sample(10      full_lighting     "Putting It All Together Again" "Putting It All Together Again")
lit_sample(11      flat_smooth_lighting "Smooth/Flat Lighting"        "Smooth/Flat Lighting")
lit_sample(12      texture_mapping   "Texture Mapping"             "Texture Mapping / Texture Mapping Example")
lit_sample(13      more_polygons     "Shaping Up, More Polygons"   "Shaping Up / More Polygons")
lit_sample(14      baked_shadows     "Texture with Shadows"        "Ideas (cont.) / Solution")
lit_sample(15      bump_to_normal    "Bump Map -> Normal Map"      "Key: Normal / Normal Map Example / Normal Map")
lit_sample(16      normal_mapping    "Normal Mapping"              "Key: Normal / Bump Mapping Example")
lit_sample(17      specular_map      "Specular Map"                "More Texture Maps / Specular Map Example")
lit_sample(18      ambient_map       "Ambient Map"                 "More Texture Maps / Ambient Map Example")
lit_sample(19      programmable_lighting "Evolution of OpenGL"       "Evolution of OpenGL")
lit_sample(20      shadow_mapping    "Shadow Mapping"              "Summary: 'we've neglected to mention shadow generation'")
lit_sample(21      gltf_model        "Another Bump Mapping Example" "Another Bump Mapping Example")
