// Messages cut to fit a buffer stay valid UTF-8 (plugin.h): the host's
// truncation (the worker's unknown-status note) and the SDK's write_error.
#include <catch2/catch.hpp>
#include <cstring>
#include <rl/host/validate.hpp>
#include <rl/sdk/error.hpp>
#include <string>

namespace v = rl::host::validate;

TEST_CASE("utf8: valid_utf8 accepts UTF-8 and refuses stray, overlong and surrogate bytes") {
  const std::string good = "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80";  // café € 😀
  CHECK(v::valid_utf8(good.data(), good.size()));
  for (const char* bad :
       {"\xFF", "a\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82", "\x80"})
    CHECK_FALSE(v::valid_utf8(bad, std::strlen(bad)));
}

TEST_CASE("utf8: truncate_utf8 never cuts inside a character") {
  for (size_t max = 0; max <= 12; ++max) {
    std::string s = "ab\xE2\x82\xAC\xF0\x9F\x98\x80z";  // 10 bytes: a b € 😀 z
    v::truncate_utf8(s, max);
    CHECK(s.size() <= max);
    CHECK(v::valid_utf8(s.data(), s.size()));
  }
  std::string s = "ab\xE2\x82\xAC";
  v::truncate_utf8(s, 4);
  CHECK(s == "ab");
}

TEST_CASE("utf8: the SDK's write_error cuts a long message on a character boundary") {
  std::string long_message(RL_ERROR_MESSAGE_CAPACITY - 2, 'x');
  long_message += "\xE2\x82\xAC\xE2\x82\xAC";  // two euro signs across the end of the buffer
  rl_error_t err{};
  rl::sdk::write_error(&err, long_message.c_str());
  const std::string written(err.message);
  CHECK(written.size() == RL_ERROR_MESSAGE_CAPACITY - 2);
  CHECK(v::valid_utf8(written.data(), written.size()));
}
