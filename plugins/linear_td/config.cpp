#include "config.hpp"

#include <string>

namespace rl::linear_td {

namespace {
constexpr const char* kId = "linear_td";
}  // namespace

void Config::validate() const {
  schema.check(*this, kId);
  if (tiles.empty()) sdk::bad_param(kId, "tiles", "[]", "give one number or one per dimension");
  if (rbf_width && !(*rbf_width > 0.0))
    sdk::bad_param(kId, "rbf_width", *rbf_width, "it needs a value > 0");
  if (!(alpha > 0.0) && method != Method::Lstd)
    sdk::bad_param(kId, "alpha", alpha, "semi-gradient methods need alpha > 0");
  if (method == Method::Lstd && !(lstd_regularizer > 0.0))
    sdk::bad_param(kId, "lstd_regularizer", lstd_regularizer,
                   "incremental LSTD starts from A⁻¹ = I / lstd_regularizer, so it needs a value "
                   "> 0");
  if (epsilon_schedule == EpsilonScheduleKind::Constant) return;
  const char* name = kSchedules[static_cast<size_t>(epsilon_schedule)];
  if (!epsilon_decay)
    sdk::bad_param(kId, "epsilon_decay", "(absent)",
                   std::string("epsilon_schedule = '") + name +
                       "' needs it (linear: the amount subtracted per episode; exponential: the "
                       "factor per episode, in (0, 1])");
  if (epsilon_schedule == EpsilonScheduleKind::Exponential &&
      !(*epsilon_decay > 0.0 && *epsilon_decay <= 1.0))
    sdk::bad_param(kId, "epsilon_decay", *epsilon_decay,
                   "an exponential schedule needs 0 < epsilon_decay <= 1");
  if (epsilon_min > epsilon)
    sdk::bad_param(
        kId, "epsilon_min", epsilon_min,
        "a decaying schedule needs epsilon_min <= epsilon (" + sdk::format_number(epsilon) + ")");
}

void Config::log_unused(const sdk::Host& host) const {
  if (fourier_scaled_alpha && features != FeatureKind::Fourier)
    host.log(RL_LOG_WARNING,
             "linear_td: fourier_scaled_alpha is ignored because features is not 'fourier'");
  if (epsilon_schedule == EpsilonScheduleKind::Constant && epsilon_decay)
    host.log(RL_LOG_WARNING,
             "linear_td: epsilon_decay is ignored because epsilon_schedule = 'constant'");
  if (method == Method::Lstd)
    host.log(RL_LOG_INFO,
             "linear_td: method = 'lstd' evaluates the uniformly random policy; epsilon and "
             "alpha are not used");
}

}  // namespace rl::linear_td
