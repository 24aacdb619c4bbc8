// The parameters that reinforce and actor_critic share: the members of
// PolicyGradientParams, each declared once in policy_gradient_rows(), which
// both agents' Configs (a PolicyGradientParams) join into their schema.
#pragma once

#include <rl/nn/mlp.hpp>
#include <rl/pg/optimizer.hpp>
#include <rl/sdk.hpp>
#include <vector>

namespace rl::pg {

// The nonlinearity after every hidden layer, in the order of kActivations.
enum class Activation { relu, tanh };
inline constexpr const char* kActivations[] = {"relu", "tanh", nullptr};
// The names of StepRule, in its order.
inline constexpr const char* kStepRules[] = {"adam", "sgd", nullptr};

inline nn::Activation nn_activation(Activation a) {
  return a == Activation::relu ? nn::Activation::relu : nn::Activation::tanh;
}

struct PolicyGradientParams {
  std::vector<int> hidden;  // hidden layer widths of every network
  Activation activation;    // after every hidden layer
  double gamma;             // discount γ
  double entropy_coef;      // β: bonus β H(π(·|S)) added to the objective
  bool discount_gradient;   // keep S&B's γ^t factor
  double log_std_init;      // box actions: the Gaussian's initial log σ
  StepRule optimizer;       // Adam or SGD for every network

  // What the rows cannot check: every layer at most 65536 units. Throws
  // sdk::invalid_argument naming `agent`.
  void validate(const char* agent) const;
};

// The docs of the shared rows that the agents word for themselves.
struct PolicyGradientDocs {
  const char* hidden;
  const char* gamma;
  const char* entropy_coef;
  const char* discount_gradient;
  const char* log_std_init;
};

// The rows of PolicyGradientParams; names, types, bounds and defaults are
// the same for both agents, the docs of some rows are each agent's own.
constexpr auto policy_gradient_rows(const PolicyGradientDocs& docs) {
  using sdk::param;
  using P = PolicyGradientParams;
  return sdk::rows(
      param("hidden", &P::hidden, {64, 64}).min(1).doc(docs.hidden),
      param("activation", &P::activation, Activation::tanh)
          .choices(kActivations)
          .doc("Nonlinearity after every hidden layer."),
      param("gamma", &P::gamma, 0.99).range(0, 1).doc(docs.gamma),
      param("entropy_coef", &P::entropy_coef, 0.0).min(0).doc(docs.entropy_coef),
      param("discount_gradient", &P::discount_gradient, false).doc(docs.discount_gradient),
      param("log_std_init", &P::log_std_init, 0.0).doc(docs.log_std_init),
      param("optimizer", &P::optimizer, StepRule::adam)
          .choices(kStepRules)
          .doc("Step rule of every network: \"adam\", or \"sgd\" (theta -= lr * gradient, as in "
               "S&B)."));
}

}  // namespace rl::pg
