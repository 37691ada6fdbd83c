# The docs/ pages' examples: the ```cpp block after a "<!-- docs-example -->" line of each
# docs/*.md page is compiled and run. All pages go into one translation unit (docs_examples.cpp,
# each page's `int main()` renamed lumbricus_docs_<page>()) so that they share the library's
# instantiations and cost one compile; `docs_examples <page>` runs one page's example, one ctest
# per page. The pages' top-level names therefore must differ (the build says so if they do not).
file(GLOB lumbricus_docs_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
set(lumbricus_docs_code "// Generated from docs/*.md by tests/docs_examples.cmake: edit the pages.\n")
string(APPEND lumbricus_docs_code "#include <cstdio>\n#include <cstring>\n")
set(lumbricus_docs_table "")
set(lumbricus_docs_names "")
foreach(page IN LISTS lumbricus_docs_pages)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page})
  file(READ ${page} text)
  string(FIND "${text}" "<!-- docs-example" at)
  if(at EQUAL -1)
    continue()
  endif()
  get_filename_component(name ${page} NAME_WE)
  string(MAKE_C_IDENTIFIER "${name}" id)
  string(SUBSTRING "${text}" 0 ${at} before)
  string(REGEX MATCHALL "\n" newlines "${before}")
  list(LENGTH newlines line)
  math(EXPR line "${line} + 3")  # the marker line, the ```cpp line, then the code
  string(REGEX MATCH "<!-- docs-example[^\n]*\n```cpp\n(.*)" _ "${text}")
  string(REGEX REPLACE "\n```.*" "\n" block "${CMAKE_MATCH_1}")
  string(FIND "${block}" "int main()" main_at)
  if(NOT block OR main_at EQUAL -1)
    message(FATAL_ERROR "docs/${name}.md: the ```cpp block after <!-- docs-example --> needs an "
                        "`int main()`")
  endif()
  string(REPLACE "int main()" "int lumbricus_docs_${id}()" block "${block}")
  string(APPEND lumbricus_docs_code "#line ${line} \"docs/${name}.md\"\n${block}")
  string(APPEND lumbricus_docs_table "      {\"${name}\", &lumbricus_docs_${id}},\n")
  list(APPEND lumbricus_docs_names ${name})
endforeach()
string(APPEND lumbricus_docs_code "#line 1 \"docs_examples.cpp (driver)\"
int main(int argc, char** argv) {
  struct Page {
    const char* name;
    int (*run)();
  };
  const Page pages[] = {
${lumbricus_docs_table}  };
  if (argc == 2)
    for (const Page& p : pages)
      if (std::strcmp(argv[1], p.name) == 0) return p.run();
  std::fprintf(stderr, \"usage: docs_examples PAGE (a docs/PAGE.md with an example)\\n\");
  return 2;
}
")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/docs_examples.cpp CONTENT "${lumbricus_docs_code}"
     @ONLY)
add_executable(docs_examples ${CMAKE_CURRENT_BINARY_DIR}/docs_examples.cpp)
target_link_libraries(docs_examples PRIVATE lumbricus_dev)
lumbricus_use_pch(docs_examples)
foreach(name IN LISTS lumbricus_docs_names)
  add_test(NAME "docs: ${name}.md example compiles and runs" COMMAND docs_examples ${name})
endforeach()
