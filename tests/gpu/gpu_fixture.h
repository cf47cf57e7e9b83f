// A Vulkan context for GPU tests with validation on: any validation message fails the test.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "vk/context.h"

namespace curtain::test {

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vk::ContextOptions o;
    o.validation = true;
    auto ctx = vk::Context::create(o);
    ASSERT_TRUE(ctx.ok()) << ctx.error().message;
    ctx_ = std::move(ctx.value());
  }
  void TearDown() override {
    if (ctx_) {
      EXPECT_EQ(ctx_->validationMessageCount(), 0u) << "Vulkan validation messages";
    }
  }
  vk::Context& ctx() { return *ctx_; }
  std::unique_ptr<vk::Context> ctx_;
};

}  // namespace curtain::test
