// The curling environment: one throw per episode.
//
// Action, box [−1, 1]³ = (speed, angle, spin):
//   release speed v = v_min + (speed + 1)/2 · (v_max − v_min)
//   aim angle     α = angle · angle_max   (α > 0 aims to the thrower's right, +x)
//   spin          ω = spin · omega_max    (ω > 0 counter-clockwise seen from above;
//                                          curls to the thrower's left, −x)
// plus Gaussian execution noise N(0, noise_speed²) on v and N(0, noise_angle²)
// on α. The stone is released on the centre line at the near hog line with
// velocity v (sin α, −cos α) and angular velocity w = −ω (sheet.hpp).
//
// Observation, box [−1, 1]^(15×4): for up to 15 stones in play, nearest the
// button first, (x / side_x, (y − y_mid) / y_half, present, own) where the y
// range [back_line_y − R, far_hog_y] maps onto [−1, 1] (clamped), present is
// 1 and own is +1 for the thrower's team, −1 for the opponent's; unused rows
// are all 0. After the throw, if 16 stones are in play the farthest is left out.
//
// Reward: "rings" the thrown stone's ring score (scoring.hpp); "end" the end
// score for the thrower's team; "distance" minus the distance from the button
// to where the thrown stone rested or was removed.
//
// Episode metrics (after the throw; 0 before it):
//   success     1 if the thrown stone rests in play in the house (score ≥ 1)
//   stone_x/_y  where the thrown stone rested (or was removed)
//   distance    its distance from the button there
//   score       its ring score (0 out of play)
//   in_play     1 if it is in play at rest
//   end_score   the end score for the thrower's team
//   sim_seconds simulated time from release until every stone rests
#pragma once

#include <memory>
#include <optional>
#include <rl/sdk.hpp>
#include <string>
#include <vector>

#include "physics.hpp"
#include "sheet.hpp"

namespace rl::curling {

enum class Reward { rings, end, distance };
enum class Integrator { fast, fixed_step };

// The parameter names of each enum's values, in order; NULL-terminated.
inline constexpr const char* kBackends[] = {"box2d", "ode", nullptr};
inline constexpr const char* kFrictions[] = {"fcv1", "constant", nullptr};
inline constexpr const char* kRewards[] = {"rings", "end", "distance", nullptr};
inline constexpr const char* kIntegrators[] = {"fast", "fixed_step", nullptr};

// The parameters of `curling`: each declared once, in `schema`.
struct CurlingConfig {
  Backend backend;
  Friction friction;
  double mu;
  bool curl;
  double curl_rate;
  double restitution;
  double noise_speed;
  double noise_angle;
  double v_min, v_max;
  double angle_max;
  double omega_max;
  int stones;                             // random stones at reset (when no layout)
  std::optional<sdk::RealMatrix> layout;  // explicit stones at reset: [x, y, team] rows
  Reward reward;
  Integrator integrator;

  static constexpr auto schema = sdk::schema<CurlingConfig>(
      sdk::param("backend", &CurlingConfig::backend, Backend::box2d)
          .choices(kBackends)
          .doc("Physics engine for the stone-stone contacts: Box2D 2.4 or ODE 0.16."),
      sdk::param("friction", &CurlingConfig::friction, IceParams{}.friction)
          .choices(kFrictions)
          .doc("Ice law: the speed-dependent fcv1 deceleration, or constant Coulomb friction mu "
               "g."),
      sdk::param("mu", &CurlingConfig::mu, IceParams{}.mu)
          .range(1e-4, 1.0)
          .doc("Friction coefficient of the ice when friction = \"constant\"."),
      sdk::param("curl", &CurlingConfig::curl, true).doc("Whether spinning stones curl."),
      sdk::param("curl_rate", &CurlingConfig::curl_rate, IceParams{}.curl_rate)
          .range(0.0, 1.0)
          .doc("k in the curl law: the direction turns at sign(spin) k v^-0.8 rad/s."),
      sdk::param("restitution", &CurlingConfig::restitution, PhysicsConfig{}.restitution)
          .range(0.0, 1.0)
          .doc("Coefficient of restitution of stone-stone collisions."),
      sdk::param("noise_speed", &CurlingConfig::noise_speed, 0.0076)
          .range(0.0, 1.0)
          .doc("Standard deviation of the Gaussian noise on the release speed, m/s."),
      sdk::param("noise_angle", &CurlingConfig::noise_angle, 0.0018)
          .range(0.0, 0.5)
          .doc("Standard deviation of the Gaussian noise on the release angle, rad."),
      sdk::param("v_min", &CurlingConfig::v_min, 1.5)
          .range(0.1, 10.0)
          .doc("Release speed for action speed = -1, m/s."),
      sdk::param("v_max", &CurlingConfig::v_max, 4.0)
          .range(0.1, 10.0)
          .doc("Release speed for action speed = +1, m/s."),
      sdk::param("angle_max", &CurlingConfig::angle_max, 0.06)
          .range(0.0, 0.5)
          .doc("Release angle for action angle = +1 (to the thrower's right), rad."),
      sdk::param("omega_max", &CurlingConfig::omega_max, 1.5707963267948966)
          .range(0.0, 20.0)
          .doc("Spin for action spin = +1 (counter-clockwise seen from above), rad/s."),
      sdk::param("stones", &CurlingConfig::stones, 0)
          .range(0, 15)
          .doc("Number of stones placed at random in and in front of the house at reset."),
      sdk::param("layout", &CurlingConfig::layout)
          .doc("Stones placed at reset instead of random ones: [[x, y, team], ...], team 0 the "
               "thrower's, 1 the opponent's."),
      sdk::param("reward", &CurlingConfig::reward, Reward::rings)
          .choices(kRewards)
          .doc("Reward: the thrown stone's ring score, the end score, or minus its distance to "
               "the button."),
      sdk::param("integrator", &CurlingConfig::integrator, Integrator::fast)
          .choices(kIntegrators)
          .doc("fast: free sliding integrated in long steps, the engine only near contacts; "
               "fixed_step: the engine at 1 ms throughout (the reference)."));

  // Checks each parameter against its row, then v_min < v_max and the
  // layout (layout_stones); throws sdk::invalid_argument naming the parameter.
  void validate() const;
  // The stones of `layout` (none without one), each checked: team 0 or 1,
  // in play, no overlap, at most 15, not together with `stones`.
  std::vector<Stone> layout_stones() const;
  // The physics backend's configuration: the ice law, restitution and
  // integrator from the parameters, the engine's own settings at their
  // defaults (physics.hpp).
  PhysicsConfig physics() const;
};

inline constexpr size_t max_observed_stones = 15;

// The stones placed at reset without a layout: `count` stones, each of team
// 0 or 1 with equal probability, centres uniform over |x| ≤ 12-ft radius,
// back_line_y ≤ y ≤ far_hog_y − 2R, redrawn until no two are closer than 2R + 1 mm.
std::vector<Stone> random_stones(int count, sdk::Rng& rng);

class CurlingEnv : public sdk::Env, public sdk::PngRender {
 public:
  explicit CurlingEnv(const CurlingConfig& config);
  // With the physics backend configured apart from config.physics() (e.g. a
  // shorter engine step, for the benchmark).
  CurlingEnv(const CurlingConfig& config, const PhysicsConfig& physics);
  CurlingEnv(const sdk::Params& params, const sdk::Host& host);

  sdk::Space observation_space() const override;
  sdk::Space action_space() const override;
  void reset(uint64_t seed, std::span<double> observation) override;
  sdk::StepResult step(std::span<const double> action, std::span<double> observation) override;
  void episode_metrics(std::vector<sdk::Metric>& out) const override;
  std::string render_png() const override;

  // For tests and the benchmark.
  const Physics& physics() const { return *physics_; }
  const std::vector<Stone>& initial_stones() const { return initial_; }
  const std::vector<Point>& path() const { return path_; }
  const Stone& thrown() const { return physics_->stones().at(thrown_); }
  // The released stone for an action, before noise.
  Stone release(std::span<const double> action) const;

 private:
  void observe(std::span<double> observation) const;

  CurlingConfig config_;
  std::vector<Stone> layout_;  // config_.layout's stones
  std::unique_ptr<Physics> physics_;
  sdk::Rng rng_;
  std::vector<Stone> initial_;
  std::vector<Point> path_;
  size_t thrown_ = 0;
  bool thrown_yet_ = false;
  double sim_seconds_ = 0.0;
};

}  // namespace rl::curling
