// The one doctest main of the suite, compiled once (an OBJECT library).
//
// Test sources that share most of their instantiations are compiled together, in one
// translation unit (tests/CMakeLists.txt, lumbricus_test_groups), and linked into each of their
// executables; lumbricus_test_source (a generated one-line source of each executable) then names
// the executable's own file, and only that file's test cases are listed and run: the same
// executables, test cases and ctest names as one translation unit per source. Empty: every test
// case of the executable.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

extern const char* const lumbricus_test_source;

int main(int argc, char** argv) {
  doctest::Context context;
  if (*lumbricus_test_source != '\0') context.addFilter("source-file", lumbricus_test_source);
  context.applyCommandLine(argc, argv);
  return context.run();
}
