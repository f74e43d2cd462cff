#pragma once

// The InputError a piece of loading code throws, for tests that check its file, line, key and
// message; a test failure (and an empty error) when it throws none.

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace kitchensim::testing_support {

template <typename Load>
InputError InputErrorOf(Load&& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "");
}

}  // namespace kitchensim::testing_support
