#include <rl/pg/optimizer.hpp>

namespace rl::pg {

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
