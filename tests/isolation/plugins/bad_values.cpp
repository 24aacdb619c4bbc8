// iso_bad_values: a tabular agent whose value function is wrong in the way
// its `fault` parameter names: a NaN or infinite value, a greedy action
// outside the action space (n, or -1), or none.
#include <limits>
#include <rl/sdk.hpp>
#include <string>
#include <vector>

namespace {

class BadValues : public rl::sdk::Agent, public rl::sdk::TabularValues {
 public:
  BadValues(const rl::sdk::Params& p, const rl::sdk::Space& obs, const rl::sdk::Space& act,
            const rl::sdk::Host&, uint64_t)
      : fault_(p.string("fault")), states_(obs.n()), actions_(act.n()) {}
  void act(std::span<const double>, bool, std::span<double> action) override { action[0] = 0; }
  std::vector<double> state_values() const override {
    std::vector<double> v(states_);
    for (uint64_t s = 0; s < states_; ++s) v[s] = 0.5 * static_cast<double>(s);
    if (fault_ == "nan") v.back() = std::numeric_limits<double>::quiet_NaN();
    if (fault_ == "inf") v.back() = -std::numeric_limits<double>::infinity();
    return v;
  }
  std::vector<int64_t> greedy_actions() const override {
    std::vector<int64_t> a(states_);
    for (uint64_t s = 0; s < states_; ++s) a[s] = static_cast<int64_t>(s % actions_);
    if (fault_ == "out_of_space") a.back() = static_cast<int64_t>(actions_);
    if (fault_ == "negative") a.back() = -1;
    return a;
  }

 private:
  std::string fault_;
  uint64_t states_, actions_;
};

const char* const kFaults[] = {"none", "nan", "inf", "out_of_space", "negative", nullptr};
constexpr rl_param_spec_t kParams[] = {
    {"fault", RL_PARAM_STRING, 0, 0, 0, "\"none\"", kFaults, "What is wrong with the values."},
};
constexpr auto kDesc =
    rl::sdk::agent_descriptor("bad_values", "Bad values", "1.0.0",
                              "Reports broken tabular values, for the isolation tests.", kParams);

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<BadValues>(&kDesc))
