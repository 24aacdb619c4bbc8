#include "config.hpp"

#include <cmath>
#include <sstream>

namespace rl::linear_td {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

Method parse_method(const std::string& name) {
  if (name == "sarsa") return Method::Sarsa;
  if (name == "q_learning") return Method::QLearning;
  if (name == "lstd") return Method::Lstd;
  throw sdk::invalid_argument("linear_td: method = '" + name +
                              "'; allowed: \"sarsa\", \"q_learning\", \"lstd\"");
}

FeatureKind parse_features(const std::string& name) {
  if (name == "tile") return FeatureKind::Tile;
  if (name == "polynomial") return FeatureKind::Polynomial;
  if (name == "fourier") return FeatureKind::Fourier;
  if (name == "rbf") return FeatureKind::Rbf;
  throw sdk::invalid_argument("linear_td: features = '" + name +
                              "'; allowed: \"tile\", \"polynomial\", \"fourier\", \"rbf\"");
}

}  // namespace

Config parse_config(const sdk::Params& params, const sdk::Host& host) {
  Config c;
  c.method = parse_method(params.string("method"));
  c.features = parse_features(params.string("features"));
  c.tilings = static_cast<uint32_t>(params.integer("tilings"));
  c.tiles.clear();
  for (int64_t t : params.ints("tiles")) {
    if (t < 1)
      throw sdk::invalid_argument("linear_td: tiles contains " + std::to_string(t) +
                                  "; every entry needs at least 1 tile");
    c.tiles.push_back(static_cast<uint32_t>(t));
  }
  if (c.tiles.empty())
    throw sdk::invalid_argument("linear_td: tiles = []; give one number or one per dimension");
  c.hash_size = static_cast<uint64_t>(params.integer("hash_size"));
  c.order = static_cast<uint32_t>(params.integer("order"));
  c.rbf_centers = static_cast<uint32_t>(params.integer("rbf_centers"));
  if (params.has("rbf_width")) {
    c.rbf_width = params.real("rbf_width");
    if (!(*c.rbf_width > 0.0))
      throw sdk::invalid_argument("linear_td: rbf_width = " + number(*c.rbf_width) +
                                  "; it needs a value > 0");
  }
  if (params.has("obs_low")) c.obs_low = params.reals("obs_low");
  if (params.has("obs_high")) c.obs_high = params.reals("obs_high");
  c.alpha = params.real("alpha");
  if (!(c.alpha > 0.0) && c.method != Method::Lstd)
    throw sdk::invalid_argument("linear_td: alpha = " + number(c.alpha) +
                                "; semi-gradient methods need alpha > 0");
  c.gamma = params.real("gamma");
  c.initial_weight = params.real("initial_weight");
  c.fourier_scaled_alpha = params.boolean("fourier_scaled_alpha");
  if (c.fourier_scaled_alpha && c.features != FeatureKind::Fourier)
    host.log(RL_LOG_WARNING,
             "linear_td: fourier_scaled_alpha is ignored because features is not 'fourier'");
  c.lstd_regularizer = params.real("lstd_regularizer");
  if (c.method == Method::Lstd && !(c.lstd_regularizer > 0.0))
    throw sdk::invalid_argument("linear_td: lstd_regularizer = " + number(c.lstd_regularizer) +
                                "; incremental LSTD starts from A⁻¹ = I / lstd_regularizer, "
                                "so it needs a value > 0");

  c.epsilon.epsilon = params.real("epsilon");
  c.epsilon.epsilon_min = params.real("epsilon_min");
  const std::string schedule = params.string("epsilon_schedule");
  // linear_td's own wording of the refusal (rl::tabular's differs).
  if (schedule != "constant" && schedule != "linear" && schedule != "exponential")
    throw sdk::invalid_argument("epsilon_schedule = '" + schedule +
                                "'; allowed: \"constant\", \"linear\", \"exponential\"");
  c.epsilon.kind = schedule == "linear"        ? EpsilonScheduleKind::Linear
                   : schedule == "exponential" ? EpsilonScheduleKind::Exponential
                                               : EpsilonScheduleKind::Constant;
  c.epsilon.decay = 0.0;  // EpsilonSchedule no longer initialises its members
  if (c.epsilon.kind != EpsilonScheduleKind::Constant) {
    if (!params.has("epsilon_decay"))
      throw sdk::invalid_argument("linear_td: epsilon_schedule = '" + schedule +
                                  "' needs epsilon_decay (linear: the amount subtracted per "
                                  "episode; exponential: the factor per episode, in (0, 1])");
    c.epsilon.decay = params.real("epsilon_decay");
    if (c.epsilon.kind == EpsilonScheduleKind::Linear && !(c.epsilon.decay >= 0.0))
      throw sdk::invalid_argument("linear_td: epsilon_decay = " + number(c.epsilon.decay) +
                                  "; a linear schedule needs epsilon_decay >= 0");
    if (c.epsilon.kind == EpsilonScheduleKind::Exponential &&
        !(c.epsilon.decay > 0.0 && c.epsilon.decay <= 1.0))
      throw sdk::invalid_argument("linear_td: epsilon_decay = " + number(c.epsilon.decay) +
                                  "; an exponential schedule needs 0 < epsilon_decay <= 1");
    if (c.epsilon.epsilon_min > c.epsilon.epsilon)
      throw sdk::invalid_argument("linear_td: epsilon_min = " + number(c.epsilon.epsilon_min) +
                                  " exceeds epsilon = " + number(c.epsilon.epsilon) +
                                  "; a decaying schedule needs epsilon_min <= epsilon");
  } else if (params.has("epsilon_decay")) {
    host.log(RL_LOG_WARNING,
             "linear_td: epsilon_decay is ignored because epsilon_schedule = 'constant'");
  }
  if (c.method == Method::Lstd)
    host.log(RL_LOG_INFO,
             "linear_td: method = 'lstd' evaluates the uniformly random policy; epsilon and "
             "alpha are not used");
  return c;
}

}  // namespace rl::linear_td
