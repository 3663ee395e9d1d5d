// One Vulkan device per test process, with the validation layer on; a fixture that fails any test
// during which the layer spoke.
#pragma once
#include <string>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "gpu/pipeline_store.h"

namespace shadelab::test {

// The process's context, created on first use with validation on.
Context& gpu();
// The process's pipeline store on that context, as compare has one for its run: for the tests of the
// sweep, which draw the same variants over and over.
PipelineStore& pipelines();

// Where failing tests write their images (SHADELAB_TEST_OUT, else the working directory).
std::string output_dir();
// The folder of test data files (SHADELAB_TEST_DATA, else tests/data beside this file).
std::string data_dir();

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override { messages_before_ = validation_message_count(); }
    void TearDown() override {
        EXPECT_EQ(validation_message_count(), messages_before_) << "the validation layer reported problems (see stderr)";
    }

private:
    int messages_before_ = 0;
};

} // namespace shadelab::test
