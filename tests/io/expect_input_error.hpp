#pragma once
// InputError messages in tests: what f() says, and a check that `open` throws an InputError
// of one line containing every fragment (the file name, the column, what is wrong).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace crater::testing {

// The message of the InputError f() throws; empty when it throws none.
template <class F>
std::string input_error_message(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

template <class F>
void expect_input_error(F open, const std::vector<std::string>& fragments) {
  try {
    open();
    ADD_FAILURE() << "accepted; expected an InputError with \"" << fragments.front() << "\"";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "\"" << f << "\" not in: " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

}  // namespace crater::testing
