// rl/host/streams.hpp — the ABI's byte streams over a std::string.
#pragma once

#include <rl/plugin.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace rl::host {

// An output stream appending to `target` (which must outlive it).
struct StringOut {
  explicit StringOut(std::string& t) : target(&t) {
    c.ctx = this;
    c.write = [](const rl_ostream_t* s, const void* data, uint64_t size) -> int64_t {
      static_cast<StringOut*>(s->ctx)->target->append(static_cast<const char*>(data), size);
      return static_cast<int64_t>(size);
    };
  }
  StringOut(const StringOut&) = delete;
  StringOut& operator=(const StringOut&) = delete;
  std::string* target;
  rl_ostream_t c;
};

// An input stream reading `source` (which must outlive it) from the start.
struct StringIn {
  explicit StringIn(const std::string& s) : source(&s) {
    c.ctx = this;
    c.read = [](const rl_istream_t* st, void* data, uint64_t size) -> int64_t {
      auto* self = static_cast<StringIn*>(st->ctx);
      const size_t n = std::min<size_t>(size, self->source->size() - self->position);
      std::memcpy(data, self->source->data() + self->position, n);
      self->position += n;
      return static_cast<int64_t>(n);
    };
  }
  StringIn(const StringIn&) = delete;
  StringIn& operator=(const StringIn&) = delete;
  const std::string* source;
  size_t position = 0;
  rl_istream_t c;
};

}  // namespace rl::host
