#pragma once
// The key of the InputError an action is refused with, or "" when it is not refused: what tests of
// input checks compare against the key they expect.
#include <string>
#include <utility>

#include "core/input_error.hpp"

namespace packbed::test {

template <class Action>
std::string refused_key(Action&& action) {
  try {
    std::forward<Action>(action)();
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

}  // namespace packbed::test
