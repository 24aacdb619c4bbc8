#include <rl/pg/optimizer.hpp>

namespace rl::pg {

StepRule step_rule_named(const std::string& name, const char* parameter) {
  if (name == "adam") return StepRule::adam;
  if (name == "sgd") return StepRule::sgd;
  throw sdk::invalid_argument(std::string("'") + parameter + "' is \"" + name +
                              "\"; allowed: \"adam\", \"sgd\"");
}

Optimizer::Optimizer(StepRule rule, nn::Index parameter_count, double alpha)
    : rule_(rule), alpha_(alpha) {
  if (rule_ == StepRule::adam) adam_ = nn::Adam<double>(parameter_count, alpha);
}

void Optimizer::step(nn::VectorOut<double> theta, const nn::VectorIn<double>& g) {
  if (rule_ == StepRule::adam)
    adam_.step(theta, g);
  else
    theta -= alpha_ * g;
}

void Optimizer::save(sdk::ByteWriter& out) const {
  if (rule_ == StepRule::adam) adam_.save(out);
}

void Optimizer::load(sdk::ByteReader& in) {
  if (rule_ == StepRule::adam) adam_.load(in);
}

}  // namespace rl::pg
