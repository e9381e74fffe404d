# Writes the course outline, docs/index.md, from the sample registry.
#   cmake -DREGISTRY=<build>/registry.json -DOUTPUT=docs/index.md [-DCHECK=ON] -P LitDocsIndex.cmake
# With CHECK, nothing is written: it fails when OUTPUT differs from what it would write.
file(READ ${REGISTRY} registry)
string(JSON count LENGTH "${registry}")
set(rows "")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
    string(JSON id GET "${registry}" ${i} id)
    string(JSON number GET "${registry}" ${i} number)
    string(JSON title GET "${registry}" ${i} title)
    string(JSON slide GET "${registry}" ${i} slide)
    string(APPEND rows "| ${number} | [${title}](../samples/${id}/README.md) | ${slide} | `${id}` |\n")
endforeach()
set(text "<!-- Generated from samples/registry.cmake by the docs_index target; do not edit. -->
# The course

One sample per topic of the lecture *Approaching Photorealism in OpenGL: Lighting*, in order.
Each adds one idea to the one before.

| # | sample | lecture slide | executable |
|---|---|---|---|
${rows}")
if(CHECK)
    file(READ ${OUTPUT} current)
    if(NOT current STREQUAL text)
        message(FATAL_ERROR "${OUTPUT} is out of date with samples/registry.cmake: "
                            "run `cmake --build --preset default --target docs_index`")
    endif()
else()
    file(WRITE ${OUTPUT} "${text}")
endif()
