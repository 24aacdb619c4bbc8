#include "support/checkpoint.hpp"

#include <rl/sdk/streams.hpp>

namespace rl::test {

std::string save_bytes(const sdk::Checkpointable& object) {
  std::string bytes;
  sdk::StringSink sink(bytes);
  sdk::ByteWriter writer(sink.stream());
  object.save(writer);
  return bytes;
}

void load_bytes(sdk::Checkpointable& object, const std::string& bytes) {
  sdk::StringSource source(bytes);
  sdk::ByteReader reader(source.stream());
  object.load(reader);
}

}  // namespace rl::test
