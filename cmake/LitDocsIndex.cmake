# Writes the course outline, docs/index.md, from the sample registry, and the registry's columns
# of the README's table of samples.
#   cmake -DREGISTRY=<build>/registry.json -DOUTPUT=docs/index.md -DPAGES=docs/pages
#         -DREADME=README.md [-DCHECK=ON] -P LitDocsIndex.cmake
# A sample links to its page and shows its thumbnail, docs/images/NN_name.png, once its page
# source docs/pages/NN_name.md exists; until then its row says so. The README's row of each
# sample keeps its last column, what the sample shows, which the registry does not hold. With
# CHECK, nothing is written: it fails when a file differs from what it would write.
file(READ ${REGISTRY} registry)
file(READ ${README} readme)
set(readme_text "${readme}")
string(JSON count LENGTH "${registry}")
set(rows "")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
    string(JSON id GET "${registry}" ${i} id)
    string(JSON number GET "${registry}" ${i} number)
    string(JSON title GET "${registry}" ${i} title)
    string(JSON slide GET "${registry}" ${i} slide)
    if(EXISTS ${PAGES}/${id}.md)
        set(picture "[<img src=\"images/${id}.png\" width=\"160\" alt=\"${title}\">](${id}.md)")
        set(name "[${title}](${id}.md)")
    else()
        set(picture "(no page yet)")
        set(name "${title}")
    endif()
    string(APPEND rows "| ${number} | ${picture} | ${name} | ${slide} | `${id}` |\n")

    string(REGEX MATCH "\n\\| ${number} \\|[^\n]*\\| ([^|\n]*) \\|\n" row "${readme_text}")
    if(NOT row)
        message(FATAL_ERROR "${README}: its table of samples has no row for ${id}")
    endif()
    set(readme_row "\n| ${number} | [<img src=\"docs/images/${id}.png\" width=\"160\" alt=\"${title}\">](docs/${id}.md) | [`${id}`](samples/${id}) | ${slide} | ${CMAKE_MATCH_1} |\n")
    string(REPLACE "${row}" "${readme_row}" readme_text "${readme_text}")
endforeach()
set(text "<!-- Generated from samples/registry.cmake by the docs_index target; do not edit. -->
# The course

One sample per topic of the lecture *Approaching Photorealism in OpenGL: Lighting*, in order.
Each adds one idea to the one before. Every page gives the idea in the lecture's terms, its
equation, the shader lines and C++ that implement it (quoted from the sources), the picture the
sample renders, what its test proves, and a few things to try.

| # | picture | sample | lecture slide | executable |
|---|---|---|---|---|
${rows}
Also: [how the suite is tested](testing.md) and [what has been measured of its
performance](performance.md).
")
if(CHECK)
    file(READ ${OUTPUT} index)
    if(NOT index STREQUAL text OR NOT readme STREQUAL readme_text)
        message(FATAL_ERROR "${OUTPUT} or ${README} is out of date with samples/registry.cmake "
                            "and docs/pages/: run `cmake --build --preset default --target docs_index`")
    endif()
else()
    file(WRITE ${OUTPUT} "${text}")
    if(NOT readme STREQUAL readme_text)
        file(WRITE ${README} "${readme_text}")
    endif()
endif()
