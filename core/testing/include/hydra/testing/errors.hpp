#pragma once
// Error-path checks for tests (GoogleTest).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hydra/error.hpp"

namespace hydra::testing {

// Runs `f`, expecting an InputError whose message contains every fragment.
template <class F>
void expect_input_error(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    for (const auto& frag : fragments)
      EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << "'" << frag << "' not in: " << e.what();
  }
}

}  // namespace hydra::testing
