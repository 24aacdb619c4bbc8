#include "curling_env.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "render_png.hpp"
#include "scoring.hpp"

namespace rl::curling {

namespace {

std::string num(double x) { return sdk::format_number(x); }

// Two stones overlap (or touch) when their centres are closer than 2R + gap.
bool overlaps(const Stone& a, const std::vector<Stone>& others, double gap) {
  return std::any_of(others.begin(), others.end(), [&](const Stone& b) {
    return std::hypot(a.x - b.x, a.y - b.y) < 2.0 * stone::radius + gap;
  });
}

}  // namespace

void CurlingConfig::validate() const {
  schema.check(*this, "curling");
  if (!(v_min < v_max))
    sdk::bad_param("curling", "v_min", v_min,
                   "must be below 'v_max' = " + sdk::format_number(v_max));
  layout_stones();
}

std::vector<Stone> CurlingConfig::layout_stones() const {
  std::vector<Stone> out;
  if (!layout) return out;
  const std::vector<double>& v = layout->values;
  const size_t columns = layout->columns;
  if (!v.empty() && columns != 3)
    throw sdk::invalid_argument(
        "curling: 'layout' must be a list of [x, y, team] rows; got rows of " +
        std::to_string(columns) + " numbers");
  if (v.size() / 3 > max_observed_stones)
    throw sdk::invalid_argument("curling: 'layout' has " + std::to_string(v.size() / 3) +
                                " stones; at most 15 are allowed");
  if (stones != 0)
    throw sdk::invalid_argument("curling: give either 'stones' (" + std::to_string(stones) +
                                ") or 'layout', not both");
  for (size_t i = 0; i + 2 < v.size(); i += 3) {
    Stone s;
    s.x = v[i];
    s.y = v[i + 1];
    const std::string row = "curling: 'layout' row " + std::to_string(i / 3 + 1) + " ";
    if (v[i + 2] != 0.0 && v[i + 2] != 1.0)
      throw sdk::invalid_argument(row + "has team " + num(v[i + 2]) + "; team must be 0 or 1");
    s.team = static_cast<int>(v[i + 2]);
    if (std::abs(s.x) + stone::radius >= sheet::side_x ||
        s.y + stone::radius < sheet::back_line_y || s.y > sheet::far_hog_y)
      throw sdk::invalid_argument(row + "places a stone at (" + num(s.x) + ", " + num(s.y) +
                                  "); it must lie in play: |x| < 2.23, -1.974 <= y <= 6.401");
    if (overlaps(s, out, 0.0))
      throw sdk::invalid_argument(row + "places a stone at (" + num(s.x) + ", " + num(s.y) +
                                  ") overlapping an earlier one");
    out.push_back(s);
  }
  return out;
}

PhysicsConfig CurlingConfig::physics() const {
  PhysicsConfig p;
  p.ice.friction = friction;
  p.ice.mu = mu;
  p.ice.curl_rate = curl ? curl_rate : 0.0;
  p.restitution = restitution;
  p.fixed_step = integrator == Integrator::fixed_step;
  return p;
}

std::vector<Stone> random_stones(int count, sdk::Rng& rng) {
  std::vector<Stone> stones;
  while (static_cast<int>(stones.size()) < count) {
    Stone s;
    s.team = static_cast<int>(rng.below(2));
    do {
      s.x = rng.uniform(-sheet::ring_12ft, sheet::ring_12ft);
      s.y = rng.uniform(sheet::back_line_y, sheet::far_hog_y - 2.0 * stone::radius);
    } while (overlaps(s, stones, 0.001));
    stones.push_back(s);
  }
  return stones;
}

CurlingEnv::CurlingEnv(const CurlingConfig& config) : CurlingEnv(config, config.physics()) {}

CurlingEnv::CurlingEnv(const CurlingConfig& config, const PhysicsConfig& physics)
    : config_(config),
      layout_((config.validate(), config.layout_stones())),
      physics_(make_physics(config.backend, physics)) {}

CurlingEnv::CurlingEnv(const sdk::Params& params, const sdk::Host&)
    : CurlingEnv(CurlingConfig::schema.read(params, "curling")) {}

sdk::Space CurlingEnv::observation_space() const {
  return sdk::Space::box({max_observed_stones, 4}, {-1.0}, {1.0});
}

sdk::Space CurlingEnv::action_space() const { return sdk::Space::box(3, -1.0, 1.0); }

void CurlingEnv::reset(uint64_t seed, std::span<double> observation) {
  rng_.reseed(seed);
  initial_ = config_.layout ? layout_ : random_stones(config_.stones, rng_);
  physics_->set_stones(initial_);
  path_.clear();
  thrown_yet_ = false;
  sim_seconds_ = 0.0;
  observe(observation);
}

Stone CurlingEnv::release(std::span<const double> action) const {
  const double v = config_.v_min + (action[0] + 1.0) / 2.0 * (config_.v_max - config_.v_min);
  const double alpha = action[1] * config_.angle_max;
  const double omega = action[2] * config_.omega_max;
  Stone s;
  s.x = 0.0;
  s.y = sheet::near_hog_y;
  s.vx = v * std::sin(alpha);
  s.vy = -v * std::cos(alpha);
  s.w = -omega;  // the frame is mirrored (sheet.hpp)
  s.team = 0;
  return s;
}

sdk::StepResult CurlingEnv::step(std::span<const double> action, std::span<double> observation) {
  Stone s = release(action);
  if (config_.noise_speed > 0.0 || config_.noise_angle > 0.0) {
    const double v = s.speed() + rng_.normal(0.0, config_.noise_speed);
    const double alpha = std::atan2(s.vx, -s.vy) + rng_.normal(0.0, config_.noise_angle);
    s.vx = std::max(v, 0.0) * std::sin(alpha);
    s.vy = -std::max(v, 0.0) * std::cos(alpha);
  }
  thrown_ = physics_->add_stone(s);
  sim_seconds_ = physics_->run_to_rest(&path_, thrown_);
  thrown_yet_ = true;

  // The hog-line rule, applied at rest.
  const Stone& t = physics_->stones()[thrown_];
  std::vector<Stone> final_stones = physics_->stones();
  if (!thrown_in_play(t)) final_stones[thrown_].in_play = false;
  const Stone& fin = final_stones[thrown_];

  sdk::StepResult r;
  r.terminated = true;
  switch (config_.reward) {
    case Reward::rings:
      r.reward = ring_score(fin);
      break;
    case Reward::end:
      r.reward = end_score(final_stones, 0);
      break;
    case Reward::distance:
      r.reward = -distance_to_button(fin);
      break;
  }
  observe(observation);
  return r;
}

void CurlingEnv::observe(std::span<double> obs) const {
  std::fill(obs.begin(), obs.end(), 0.0);
  std::vector<Stone> in;
  for (size_t i = 0; i < physics_->stones().size(); ++i) {
    Stone s = physics_->stones()[i];
    if (thrown_yet_ && i == thrown_ && !thrown_in_play(s)) s.in_play = false;
    if (s.in_play) in.push_back(s);
  }
  std::stable_sort(in.begin(), in.end(), [](const Stone& a, const Stone& b) {
    return distance_to_button(a) < distance_to_button(b);
  });
  constexpr double y_low = sheet::back_line_y - stone::radius, y_high = sheet::far_hog_y;
  for (size_t k = 0; k < std::min(in.size(), max_observed_stones); ++k) {
    obs[4 * k + 0] = std::clamp(in[k].x / sheet::side_x, -1.0, 1.0);
    obs[4 * k + 1] = std::clamp((2.0 * in[k].y - (y_low + y_high)) / (y_high - y_low), -1.0, 1.0);
    obs[4 * k + 2] = 1.0;
    obs[4 * k + 3] = in[k].team == 0 ? 1.0 : -1.0;
  }
}

void CurlingEnv::episode_metrics(std::vector<sdk::Metric>& out) const {
  double x = 0, y = 0, distance = 0, score = 0, in_play = 0, end = 0;
  if (thrown_yet_) {
    std::vector<Stone> stones = physics_->stones();
    if (!thrown_in_play(stones[thrown_])) stones[thrown_].in_play = false;
    const Stone& t = stones[thrown_];
    x = t.x;
    y = t.y;
    distance = distance_to_button(t);
    score = ring_score(t);
    in_play = t.in_play ? 1.0 : 0.0;
    end = end_score(stones, 0);
  }
  out.push_back({"success", score >= 1.0 ? 1.0 : 0.0});
  out.push_back({"stone_x", x});
  out.push_back({"stone_y", y});
  out.push_back({"distance", distance});
  out.push_back({"score", score});
  out.push_back({"in_play", in_play});
  out.push_back({"end_score", end});
  out.push_back({"sim_seconds", sim_seconds_});
}

std::string CurlingEnv::render_png() const {
  RenderInput in;
  in.initial = initial_;
  in.final_stones = physics_->stones();
  in.path = path_;
  in.thrown = thrown_yet_ ? static_cast<long>(thrown_) : -1;
  if (thrown_yet_) {
    std::vector<sdk::Metric> m;
    episode_metrics(m);
    std::ostringstream caption;
    caption.precision(3);
    caption << physics_->name() << ": ring score " << m[4].value << ", end score " << m[6].value
            << ", distance " << m[3].value << " m" << (m[5].value == 0.0 ? " (out of play)" : "");
    in.caption = caption.str();
  }
  return curling::render_png(in);
}

}  // namespace rl::curling
