// rl/sdk/streams.hpp — the ABI's byte streams over a std::string, for hosts,
// tests and tools that save or load an instance in memory.
//
//   std::string bytes;
//   rl::sdk::StringSink sink(bytes);
//   state->save(agent, sink.stream(), &err);
//   rl::sdk::StringSource source(bytes);
//   state->load(agent, source.stream(), &err);
#pragma once

#include <rl/plugin.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace rl::sdk {

// An output stream appending to `target`, which must outlive it.
class StringSink {
 public:
  explicit StringSink(std::string& target) : target_(&target), c_{this, &write} {}
  StringSink(const StringSink&) = delete;
  StringSink& operator=(const StringSink&) = delete;

  const rl_ostream_t* stream() const { return &c_; }

 private:
  static int64_t write(const rl_ostream_t* s, const void* data, uint64_t size) {
    static_cast<StringSink*>(s->ctx)->target_->append(static_cast<const char*>(data), size);
    return static_cast<int64_t>(size);
  }
  std::string* target_;
  rl_ostream_t c_;
};

// An input stream reading `source`, which must outlive it, from the start.
class StringSource {
 public:
  explicit StringSource(const std::string& source) : source_(&source), c_{this, &read} {}
  StringSource(const StringSource&) = delete;
  StringSource& operator=(const StringSource&) = delete;

  const rl_istream_t* stream() const { return &c_; }
  // Bytes read so far.
  size_t position() const { return position_; }

 private:
  static int64_t read(const rl_istream_t* s, void* data, uint64_t size) {
    auto* self = static_cast<StringSource*>(s->ctx);
    const size_t n = std::min<size_t>(size, self->source_->size() - self->position_);
    std::memcpy(data, self->source_->data() + self->position_, n);
    self->position_ += n;
    return static_cast<int64_t>(n);
  }
  const std::string* source_;
  size_t position_ = 0;
  rl_istream_t c_;
};

}  // namespace rl::sdk
