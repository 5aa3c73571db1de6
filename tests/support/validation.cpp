#include "validation.h"

#include <cstdint>
#include <memory>

namespace test {
namespace {

std::unique_ptr<engine::Context>& sharedContextSlot() {
    static std::unique_ptr<engine::Context> context;
    return context;
}

uint32_t messageCount() { return sharedContextSlot() ? sharedContextSlot()->validationMessageCount() : 0; }

// The message count when the current test began, and when it last asserted
// that validation was silent.
uint32_t countAtTestStart = 0;
uint32_t countAtLastCheck = 0;

class UncheckedValidationFailsTheTest : public testing::EmptyTestEventListener {
    void OnTestStart(const testing::TestInfo&) override { countAtTestStart = countAtLastCheck = messageCount(); }

    // Runs while the test is still current, so the failure is the test's.
    void OnTestEnd(const testing::TestInfo&) override {
        const uint32_t unchecked = messageCount() - countAtLastCheck;
        if (unchecked != 0)
            ADD_FAILURE() << "validation reported " << unchecked
                          << " message(s) after the test's last EXPECT_VALIDATION_SILENT(), or in a test without "
                             "one (see stderr)";
    }
};

// Installed before main, so that it sees every test gtest_main runs.
const bool kListenerInstalled = [] {
    testing::UnitTest::GetInstance()->listeners().Append(new UncheckedValidationFailsTheTest);
    return true;
}();

}  // namespace

std::unique_ptr<engine::Context> makeValidatedContext() {
    engine::ContextOptions options;
    options.validation = true;
    options.synchronizationValidation = true;
    return std::make_unique<engine::Context>(options);
}

engine::Context& sharedContext() {
    std::unique_ptr<engine::Context>& context = sharedContextSlot();
    if (!context) {
        context = makeValidatedContext();
        // What making the context reported comes from the machine's Vulkan
        // installation, not from the test that happened to make it first.
        countAtTestStart = countAtLastCheck = context->validationMessageCount();
    }
    return *context;
}

testing::AssertionResult validationSilent() {
    const uint32_t messages = messageCount() - countAtTestStart;
    countAtLastCheck = messageCount();
    if (messages == 0) return testing::AssertionSuccess();
    return testing::AssertionFailure() << "validation reported " << messages
                                       << " message(s) during this test (see stderr)";
}

}  // namespace test
