#pragma once
// Test support (namespace lumbricus::test, like every tests/support header): files the tests
// write go to the build tree's scratch directory.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace lumbricus::test {

/// A path in the directory ctest gives the tests (LUMBRICUS_TEST_TMP; /tmp outside ctest).
inline std::string tmp_path(const std::string& name) {
  const char* dir = std::getenv("LUMBRICUS_TEST_TMP");
  return std::string(dir ? dir : "/tmp") + "/" + name;
}

/// The whole content of a file ("" if it cannot be read).
inline std::string read_file(const std::string& path) {
  std::ifstream is(path);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

}  // namespace lumbricus::test
