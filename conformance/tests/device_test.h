// Base fixture for tests that need a Vulkan device: opens the default one (lavapipe) or
// skips with the loader's one-line reason — never a silent pass.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "conformance/backends/select.h"
#include "model/error.h"

namespace brdfgen::testing {

class VulkanDeviceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      backend_ = backends::openBackend("vulkan", "");
    } catch (const UserError& e) {
      GTEST_SKIP() << "no Vulkan device: " << e.what();
    }
  }
  std::unique_ptr<backends::Backend> backend_;
};

// The same, opened once per suite: for suites of many cases (Base may be TestWithParam<P>).
template <class Base = ::testing::Test>
class SharedVulkanDeviceTest : public Base {
 protected:
  static void SetUpTestSuite() {
    try {
      backend_ = backends::openBackend("vulkan", "").release();
    } catch (const UserError& e) {
      skip_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    delete backend_;
    backend_ = nullptr;
  }
  void SetUp() override {
    if (!backend_) GTEST_SKIP() << "no Vulkan device: " << skip_;
  }
  static inline backends::Backend* backend_ = nullptr;
  static inline std::string skip_;
};

}  // namespace brdfgen::testing
