// Base fixture for tests that need a Vulkan device: opens the default one (lavapipe) or
// skips with the loader's one-line reason — never a silent pass.
#pragma once
#include <gtest/gtest.h>

#include <memory>

#include "conformance/backends/select.h"
#include "gen/error.h"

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

}  // namespace brdfgen::testing
