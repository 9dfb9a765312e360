#pragma once
// Shared by the scenario tests: the ScenarioError a parse throws, so a test
// can check the key and the message it names. A parse that throws none is a
// test failure.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/scenario/scenario_error.hpp"

// `input` is what was parsed, shown when no error came.
inline covernet::core::ScenarioError scenario_error_from(const std::function<void()>& parse,
                                                         const std::string& input = "") {
  try {
    parse();
  } catch (const covernet::core::ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ScenarioError" << (input.empty() ? "" : " for:\n" + input);
  return covernet::core::ScenarioError("", "");
}
