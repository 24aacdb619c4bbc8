// A physics backend: place stones, throw one, advance until all rest.
//
// The driver here is shared by both engines. Free sliding (no contact
// possible) is integrated by IceLaw::slide with long steps; the engine is
// stepped at `dt` only while two stones may touch within the next two steps
// (their gap, less a margin, could close at the sum of their speeds). With
// `fixed_step` the engine is stepped at `dt` throughout, with the same ice
// law applied as a velocity update before every step: the reference.
//
// Out of play (removed at once): a stone that touches a side line
// (|x| + R ≥ side_x) or lies entirely beyond the back line (y + R < back_line_y).
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ice_law.hpp"
#include "sheet.hpp"

namespace rl::curling {

// The defaults here are the environment's (curling_env.hpp's schema reads them).
struct PhysicsConfig {
  IceParams ice;
  double restitution = 1.0;     // stone–stone
  double stone_friction = 0.2;  // stone–stone
  bool fixed_step = false;      // engine at dt all the way (the reference)
  double dt = 1e-3;             // engine step, s
  double max_seconds = 300.0;   // safety stop for one throw
  // Cross-check (ODE only, constant friction, no curl): the ice's friction
  // is the engine's own Coulomb contact friction with the plane, μ scaled by
  // the normal force, instead of the ice law; the engine runs at dt throughout.
  bool engine_friction = false;
};

class Physics {
 public:
  explicit Physics(const PhysicsConfig& config);
  virtual ~Physics() = default;
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Replaces every stone on the sheet (at rest or moving).
  void set_stones(const std::vector<Stone>& stones);
  // Adds a stone (e.g. the thrown one); returns its index.
  size_t add_stone(const Stone& stone);
  const std::vector<Stone>& stones() const { return stones_; }

  // Runs until every stone rests or is out of play, recording the path of
  // stone `tracked` (if any). Returns the simulated seconds.
  double run_to_rest(std::vector<Point>* path = nullptr,
                     size_t tracked = std::numeric_limits<size_t>::max());
  // One engine step of dt with the ice law applied first (for tests that
  // watch a collision); returns false when nothing moves.
  bool engine_step_once();

  // Engine steps taken so far (the rest was free sliding).
  size_t engine_steps() const { return engine_steps_; }
  const PhysicsConfig& config() const { return config_; }
  const IceLaw& ice() const { return ice_; }
  virtual const char* name() const = 0;

 protected:
  // Engine hooks. Indices follow stones(); removed stones are never touched.
  virtual void engine_clear() = 0;
  virtual void engine_add(const Stone& s) = 0;
  virtual void engine_set(size_t i, const Stone& s) = 0;  // position and velocity
  virtual void engine_set_velocity(size_t i, const Stone& s) = 0;
  virtual void engine_get(size_t i, Stone& s) const = 0;  // position and velocity
  virtual void engine_remove(size_t i) = 0;
  virtual void engine_step(double dt) = 0;

 private:
  void remove_out_of_play();
  double contact_horizon() const;
  double boundary_horizon() const;
  void engine_advance();

  PhysicsConfig config_;
  IceLaw ice_;
  std::vector<Stone> stones_;
  bool synced_ = false;  // the engine holds the stones' current state
  size_t engine_steps_ = 0;
  std::vector<Point>* path_ = nullptr;
  size_t tracked_ = 0;
};

enum class Backend { box2d, ode };

std::unique_ptr<Physics> make_physics(Backend backend, const PhysicsConfig& config);

}  // namespace rl::curling
