// Fuzz target: every decoder the host runs on bytes from a worker (and the
// worker's decoder of the host's environment model). The first byte picks
// the decoder. Built with libFuzzer (-DRL_FUZZ=ON, clang) or as a
// replay program: `fuzz_worker_messages FILE_OR_DIR...`.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "wire.hpp"

using namespace rl::isolation;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t which = data[0] % 9;
  ++data;
  --size;
  try {
    switch (which) {
      case 0:
        (void)wire::decode_protections(data, size);
        break;
      case 1:
        (void)wire::decode_loaded(data, size);
        break;
      case 2:
        (void)wire::decode_created(data, size);
        break;
      case 3:
        (void)wire::decode_exit_report(data, size);
        break;
      case 4: {
        wire::ReplyBytes r{};
        std::memcpy(&r, data, size < sizeof r ? size : sizeof r);
        (void)wire::check_reply(r, 1);
        break;
      }
      case 5: {
        double a[4] = {};
        std::memcpy(a, data, size < sizeof a ? size : sizeof a);
        const double low[4] = {-1, -1, -1, -1}, high[4] = {1, 1, 1, 1};
        rl_space_t box{};
        box.kind = RL_SPACE_BOX;
        box.rank = 1;
        box.shape[0] = 4;
        box.size = 4;
        box.low = low;
        box.high = high;
        (void)wire::check_action(a, box);
        rl_space_t d{};
        d.kind = RL_SPACE_DISCRETE;
        d.n = 4;
        d.size = 1;
        (void)wire::check_action(a, d);
        break;
      }
      case 6:
        (void)wire::decode_ext_reply(data, size);
        break;
      case 7: {
        // The host's model, as the worker decodes it; then every (s, a) served.
        const wire::EnvModel m = wire::decode_env_model(data, size);
        for (uint64_t s = 0; s < m.states; ++s)
          for (uint64_t a = 0; a < m.actions; ++a)
            if (!wire::check_outcomes(m.at(s, a), m.states).empty())
              std::abort();  // let through unchecked
        break;
      }
      case 8: {
        const wire::ExtReply r = wire::decode_ext_reply(data, size);
        rl_space_t d{};
        d.kind = RL_SPACE_DISCRETE;
        d.n = 4;
        d.size = 1;
        (void)wire::check_tabular_values(r.values, r.greedy, d);
        break;
      }
    }
  } catch (const wire::DecodeError&) {
  }
  return 0;
}

#ifndef RL_LIBFUZZER
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

int main(int argc, char** argv) {
  size_t runs = 0;
  for (int i = 1; i < argc; ++i) {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(argv[i])) {
      for (const auto& e : std::filesystem::directory_iterator(argv[i])) files.push_back(e.path());
    } else {
      files.emplace_back(argv[i]);
    }
    for (const auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
      LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
      // Every prefix too: truncations are the commonest malformed input.
      for (size_t n = 0; n < bytes.size(); ++n) LLVMFuzzerTestOneInput(bytes.data(), n);
      ++runs;
    }
  }
  std::cout << "replayed " << runs << " inputs\n";
  return 0;
}
#endif
