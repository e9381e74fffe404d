# The sample registry: one line per sample, in course order. It drives the executables, their
# ctest tests and the docs index. Numbers are stable once published.
#
#          number  id                title                         lecture slide
lit_sample(01      unlit             "Without Lighting or Color"   "Without Lighting or Color / So Ugly")
lit_sample(02      flat_shading      "Flat Shading"                "Flat Shading")
lit_sample(03      smooth_shading    "Smooth Shading"              "Smooth Shading")
lit_sample(04      lighting_components "Lighting 101"             "Lighting 101")
