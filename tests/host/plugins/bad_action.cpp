// An agent that returns an action outside its space after a few steps.
// Built twice: with BAD_ACTION_DISCRETE it offers the integer calls
// (RL_EXT_AGENT_DISCRETE) too, and the bad action comes through those.
#include <rl/sdk.hpp>

namespace {

class BadAction : public rl::sdk::Agent
#ifdef BAD_ACTION_DISCRETE
    ,
                  public rl::sdk::DiscreteAgent
#endif
{
 public:
  BadAction(const rl::sdk::Params& p, const rl::sdk::Space&, const rl::sdk::Space& action,
            const rl::sdk::Host&, uint64_t)
      : n_(action.n()), after_(p.integer("after")) {}
  void act(std::span<const double>, bool, std::span<double> action) override {
    action[0] = static_cast<double>(next_action());
  }
  uint64_t act_discrete(uint64_t, bool) { return next_action(); }

 private:
  uint64_t next_action() { return steps_++ < after_ ? 0 : n_; }  // n is one past the last action

  uint64_t n_;
  int64_t after_;
  int64_t steps_ = 0;
};

constexpr rl_param_spec_t kParams[] = {
    {"after", RL_PARAM_INT, RL_PARAM_HAS_MIN, 0, 0, "3", nullptr,
     "Steps with a valid action before the bad one."},
};
constexpr auto kBad = rl::sdk::agent_descriptor("bad_action", "Bad action", "1.0.0",
                                                "Returns an out-of-space action.", kParams);

}  // namespace

RL_SDK_EXPORT(rl::sdk::agent_plugin<BadAction>(&kBad))
