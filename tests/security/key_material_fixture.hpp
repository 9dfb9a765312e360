#pragma once
// A key-material folder written by the library for the tests of
// tests/security: three processes (two SNs and the clock) in a scratch folder
// removed after the test.

#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "security/key_material.hpp"

namespace covernet::security::testing {

inline KeyMaterialRequest three_process_request(int days = 30) {
  KeyMaterialRequest r;
  r.scenario = "fixture";
  r.days = days;
  r.now = std::time(nullptr);
  r.processes = {
      {"sn0", "sn", {{"covernet/envelope/*", "covernet/step_done"}, {"covernet/envelope/sn0"}}},
      {"sn1", "sn", {{"covernet/envelope/*", "covernet/step_done"}, {"covernet/envelope/sn1"}}},
      {"clock", "clock", {{"covernet/clock_tick/*"}, {"covernet/step_done"}}},
  };
  return r;
}

class KeyMaterialTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = std::filesystem::temp_directory_path() /
               ("covernet security " + std::string(info->name()) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(scratch_);
    std::filesystem::create_directories(scratch_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(scratch_, ec);
  }
  // A fresh folder <scratch>/<name> from three_process_request().
  std::filesystem::path init(const std::string& name = "keys",
                             ProtectionProfile protection = ProtectionProfile::encrypt) {
    const std::filesystem::path dir = scratch_ / name;
    KeyMaterialRequest request = three_process_request();
    request.protection = protection;
    write_key_material(dir, request);
    return dir;
  }
  std::filesystem::path scratch_;
};

}  // namespace covernet::security::testing
