// Same seed, same episode; a checkpoint continues exactly.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>

#include "test_support.hpp"

using namespace rl::gridworld;

namespace {

struct Step {
  uint32_t state;
  double reward;
  bool terminal;
  bool operator==(const Step&) const = default;
};

// An episode of at most `length` steps with actions from a generator seeded
// by `policy_seed` (the environment has its own, seeded by reset).
std::vector<Step> episode(GridWorld& env, uint64_t env_seed, uint64_t policy_seed, int length) {
  rl::sdk::Rng policy(policy_seed);
  std::vector<Step> out;
  env.reset(env_seed);
  for (int k = 0; k < length; ++k) {
    const Outcome& o = env.step(static_cast<uint32_t>(policy.below(env.dynamics().actions())));
    out.push_back({o.next, o.reward, o.terminal != 0});
    if (o.terminal) break;
  }
  return out;
}

}  // namespace

TEST_CASE("determinism: same seed, same trajectory, another seed, another one") {
  Config c = preset("frozenlake8x8");
  c.trap = TrapMode::Penalty;  // long episodes, so the comparison means something
  c.target_terminal = false;
  GridWorld a(c), b(c);
  const auto first = episode(a, 11, 5, 300);
  REQUIRE(first.size() == 300);
  CHECK(episode(b, 11, 5, 300) == first);
  CHECK(episode(a, 11, 5, 300) == first);  // reset really reseeds
  CHECK(episode(a, 12, 5, 300) != first);  // only the environment's seed differs
}

namespace {

struct Buffer {
  std::string bytes;
  size_t read_at = 0;
  static int64_t write(const rl_ostream_t* s, const void* p, uint64_t n) {
    static_cast<Buffer*>(s->ctx)->bytes.append(static_cast<const char*>(p), n);
    return static_cast<int64_t>(n);
  }
  static int64_t read(const rl_istream_t* s, void* p, uint64_t n) {
    auto* b = static_cast<Buffer*>(s->ctx);
    const size_t k = std::min<size_t>(n, b->bytes.size() - b->read_at);
    std::memcpy(p, b->bytes.data() + b->read_at, k);
    b->read_at += k;
    return static_cast<int64_t>(k);
  }
};

}  // namespace

TEST_CASE("determinism: save mid-episode, load, and the rest of the episode repeats") {
  Config c = preset("frozenlake4x4");
  c.trap = TrapMode::Penalty;
  GridWorld env(c);
  env.reset(7);
  for (uint32_t a : {Right, Right, Down, Left, Up, Right}) env.step(a);
  Buffer buffer;
  const rl_ostream_t out{&buffer, &Buffer::write};
  rl::sdk::ByteWriter writer(&out);
  env.save(writer);
  std::vector<rl::sdk::Metric> before;
  env.episode_metrics(before);

  const auto rest = [&] {
    std::vector<uint32_t> states;
    for (int k = 0; k < 50; ++k) states.push_back(env.step(static_cast<uint32_t>(k % 4)).next);
    return states;
  };
  const auto first = rest();

  GridWorld other(c);
  const rl_istream_t in{&buffer, &Buffer::read};
  rl::sdk::ByteReader reader(&in);
  other.load(reader);
  std::vector<rl::sdk::Metric> loaded;
  other.episode_metrics(loaded);
  REQUIRE(loaded.size() == before.size());
  for (size_t i = 0; i < loaded.size(); ++i) CHECK(loaded[i].value == before[i].value);
  std::vector<uint32_t> second;
  for (int k = 0; k < 50; ++k) second.push_back(other.step(static_cast<uint32_t>(k % 4)).next);
  CHECK(second == first);

  // A checkpoint of another map is refused.
  buffer.read_at = 0;
  GridWorld lecture(preset("lecture3x3"));
  rl::sdk::ByteReader again(&in);
  REQUIRE_THROWS_WITH(lecture.load(again), Catch::Matchers::Contains("16 cells"));
}
