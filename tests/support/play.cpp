#include "support/play.hpp"

namespace rl::test {

const rl_plugin_descriptor_t kTestEnvDescriptor = {RL_ABI_VERSION_INIT,
                                                   "test_env",
                                                   "Test environment",
                                                   "0.0.0",
                                                   RL_PLUGIN_ENVIRONMENT,
                                                   "An environment object a test made itself.",
                                                   nullptr,
                                                   0};
const rl_plugin_descriptor_t kTestAgentDescriptor = {RL_ABI_VERSION_INIT,
                                                     "test_agent",
                                                     "Test agent",
                                                     "0.0.0",
                                                     RL_PLUGIN_AGENT,
                                                     "An agent object a test made itself.",
                                                     nullptr,
                                                     0};

}  // namespace rl::test
