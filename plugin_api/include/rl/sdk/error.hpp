// rl/sdk/error.hpp — errors as exceptions inside a plugin, as statuses at the edge.
#pragma once

#include <rl/plugin.h>

#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace rl::sdk {

// Throw inside a plugin; the SDK's adapters turn it into `status` + message.
class Error : public std::runtime_error {
 public:
  Error(rl_status_t status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  rl_status_t status() const noexcept { return status_; }

 private:
  rl_status_t status_;
};

inline Error invalid_argument(const std::string& message) {
  return Error(RL_STATUS_INVALID_ARGUMENT, message);
}

// Writes `message` into the host's error slot, truncating at its capacity on
// a character boundary (never inside a UTF-8 sequence).
inline void write_error(rl_error_t* err, const char* message) noexcept {
  if (err == nullptr) return;
  size_t n = std::strlen(message);
  if (n >= sizeof err->message) {
    n = sizeof err->message - 1;
    while (n > 0 && (static_cast<unsigned char>(message[n]) & 0xC0) == 0x80) --n;
  }
  std::memcpy(err->message, message, n);
  err->message[n] = '\0';
}

namespace detail {

// The status and message of the exception being handled; call it only from
// inside a catch block. Out of line and cold, so that the try blocks on the
// hot paths stay small enough to inline.
[[gnu::cold, gnu::noinline]] inline rl_status_t exception_status(rl_error_t* err) noexcept {
  try {
    throw;
  } catch (const Error& e) {
    write_error(err, e.what());
    return e.status();
  } catch (const std::invalid_argument& e) {
    write_error(err, e.what());
    return RL_STATUS_INVALID_ARGUMENT;
  } catch (const std::bad_alloc&) {
    write_error(err, "out of memory");
    return RL_STATUS_INTERNAL;
  } catch (const std::exception& e) {
    write_error(err, e.what());
    return RL_STATUS_INTERNAL;
  } catch (...) {
    write_error(err, "unknown exception");
    return RL_STATUS_INTERNAL;
  }
}

}  // namespace detail

// Runs `body` and converts any exception into a status; nothing unwinds
// across the C boundary. Always inlined, so that `body` is too.
template <class Body>
[[gnu::always_inline]] inline rl_status_t guard(rl_error_t* err, Body&& body) noexcept {
  try {
    body();
    return RL_STATUS_OK;
  } catch (...) {
    return detail::exception_status(err);
  }
}

// Throws Error(status, message); out of line, for the checks on hot paths.
[[noreturn, gnu::cold, gnu::noinline]] inline void fail(rl_status_t status, const char* message) {
  throw Error(status, message);
}

}  // namespace rl::sdk
