#pragma once
// The validation layer on the tests' Vulkan context (core and synchronisation
// validation). A test that renders ends with EXPECT_VALIDATION_SILENT(), so
// that it says that validation stayed silent and a failure names the test. A
// listener is the safety net: it fails any test in which validation spoke
// after the test's last EXPECT_VALIDATION_SILENT(), or in a test without one.

#include <memory>

#include <gtest/gtest.h>

#include "reflect/vulkan/context.h"

namespace test {

// The one validated context of the test program, made on first use: creating
// one with validation costs far more than a small render.
engine::Context& sharedContext();
// A context of its own, for a test that must see the device from nothing
// (an allocator's blocks, say); the test checks its message count itself.
std::unique_ptr<engine::Context> makeValidatedContext();

// Success when validation reported nothing during the current test (since
// the shared context was made, when the test made it); otherwise a failure
// that names the count.
testing::AssertionResult validationSilent();

}  // namespace test

#define EXPECT_VALIDATION_SILENT() EXPECT_TRUE(::test::validationSilent())
