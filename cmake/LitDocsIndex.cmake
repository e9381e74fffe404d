# Writes the course outline, docs/index.md, from the sample registry, and the README's table of
# samples from it too.
#   cmake -DREGISTRY=<build>/registry.json -DOUTPUT=docs/index.md -DPAGES=docs/pages
#         -DREADME=README.md [-DCHECK=ON] -P LitDocsIndex.cmake
# A sample links to its page and shows its thumbnail, docs/images/NN_name.png, once its page
# source docs/pages/NN_name.md exists; until then its row says so. The README's table has one row
# per sample, in the registry's order; each keeps its last column, what the sample shows, which
# the registry does not hold (a new sample's row is added by hand first). With CHECK, nothing is
# written: it fails when a file differs from what it would write.
file(READ ${REGISTRY} registry)
file(READ ${README} readme)
set(readme_header "| # | picture | sample | lecture slide | what it shows |\n|---|---|---|---|---|\n")
string(FIND "${readme}" "${readme_header}" table_start)
if(table_start LESS 0)
    message(FATAL_ERROR "${README}: no table of samples (its header: ${readme_header})")
endif()
string(LENGTH "${readme_header}" header_length)
math(EXPR rows_start "${table_start} + ${header_length}")
string(SUBSTRING "${readme}" ${rows_start} -1 after_header)
string(REGEX MATCH "^(\\|[^\n]*\n)*" old_rows "${after_header}")
string(LENGTH "${old_rows}" old_rows_length)
string(SUBSTRING "${readme}" 0 ${rows_start} readme_before)
math(EXPR rows_end "${rows_start} + ${old_rows_length}")
string(SUBSTRING "${readme}" ${rows_end} -1 readme_after)

string(JSON count LENGTH "${registry}")
set(rows "")
set(readme_rows "")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
    string(JSON id GET "${registry}" ${i} id)
    string(JSON number GET "${registry}" ${i} number)
    string(JSON title GET "${registry}" ${i} title)
    string(JSON slide GET "${registry}" ${i} slide)
    string(REGEX MATCH "\\| \\[`${id}`\\]\\(samples/${id}\\) \\|[^\n]*\\| ([^|\n]*) \\|\n"
           row "${old_rows}")
    if(NOT row)
        message(FATAL_ERROR "${README}: its table of samples has no row for ${id}: add one "
                            "ending in what the sample shows (docs_index writes its other columns)")
    endif()
    set(what "${CMAKE_MATCH_1}")
    if(EXISTS ${PAGES}/${id}.md)
        set(picture "[<img src=\"images/${id}.png\" width=\"160\" alt=\"${title}\">](${id}.md)")
        set(name "[${title}](${id}.md)")
        set(readme_picture
            "[<img src=\"docs/images/${id}.png\" width=\"160\" alt=\"${title}\">](docs/${id}.md)")
    else()
        set(picture "(no page yet)")
        set(name "${title}")
        set(readme_picture "(no page yet)")
    endif()
    string(APPEND rows "| ${number} | ${picture} | ${name} | ${slide} | `${id}` |\n")
    string(APPEND readme_rows
           "| ${number} | ${readme_picture} | [`${id}`](samples/${id}) | ${slide} | ${what} |\n")
endforeach()
set(readme_text "${readme_before}${readme_rows}${readme_after}")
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
