// A C++ class's checkpoint in memory, over the SDK's rl::sdk::StringSink and
// StringSource (for an instance through the ABI, use those streams with its
// state extension).
#pragma once

#include <rl/sdk.hpp>
#include <string>

namespace rl::test {

std::string save_bytes(const sdk::Checkpointable& object);
void load_bytes(sdk::Checkpointable& object, const std::string& bytes);

}  // namespace rl::test
