// agent.cpp — rlhost._core.Agent: an agent plugin driven from Python with the
// ABI's calls (begin_episode, act, observe, end_episode), its saved state
// and its metrics; the call order is checked here before the plugin sees it.
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <rl/host/calls.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/params.hpp>
#include <rl/host/seeds.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/status.hpp>

#include "core.hpp"

namespace rl::python {

namespace {

// A space described by a dict (rlhost.spaces' to_core), owning its bounds.
struct OwnedSpace {
  rl_space_t space{};
  std::vector<double> low, high;

  explicit OwnedSpace(const py::dict& d, const char* which) {
    const std::string kind = py::str(d["kind"]);
    if (kind == "discrete") {
      const auto n = d["n"].cast<int64_t>();
      if (n < 1) throw py::value_error(std::string(which) + " space: Discrete needs n >= 1");
      space.kind = RL_SPACE_DISCRETE;
      space.n = static_cast<uint64_t>(n);
      space.size = 1;
      return;
    }
    const auto lo =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["low"]);
    const auto hi =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["high"]);
    if (!lo || !hi || lo.ndim() < 1 || lo.ndim() > RL_SPACE_MAX_RANK || lo.size() != hi.size() ||
        lo.ndim() != hi.ndim())
      throw py::value_error(std::string(which) + " space: a Box of rank 1 to " +
                            std::to_string(RL_SPACE_MAX_RANK) + " with low and high of one shape");
    space.kind = RL_SPACE_BOX;
    space.rank = static_cast<uint32_t>(lo.ndim());
    for (uint32_t i = 0; i < space.rank; ++i) space.shape[i] = static_cast<uint64_t>(lo.shape(i));
    space.size = static_cast<uint64_t>(lo.size());
    low.assign(lo.data(), lo.data() + lo.size());
    high.assign(hi.data(), hi.data() + hi.size());
    space.low = low.data();
    space.high = high.data();
    host::validate_space(space, std::string("make_agent"), which);
  }
  OwnedSpace(const OwnedSpace&) = delete;
};

int64_t append(const rl_ostream_t* s, const void* buffer, uint64_t size) {
  static_cast<std::string*>(s->ctx)->append(static_cast<const char*>(buffer), size);
  return static_cast<int64_t>(size);
}

struct Input {
  const std::string* data;
  size_t at = 0;
};
int64_t take(const rl_istream_t* s, void* buffer, uint64_t size) {
  auto* in = static_cast<Input*>(s->ctx);
  const size_t n = std::min<size_t>(size, in->data->size() - in->at);
  std::memcpy(buffer, in->data->data() + in->at, n);
  in->at += n;
  return static_cast<int64_t>(n);
}

class PyAgent {
 public:
  PyAgent(const std::string& plugin, const py::dict& obs, const py::dict& act, uint64_t seed,
          const py::dict& params)
      : obs_(obs, "observation"), act_(act, "action"), host_("rlhost-python") {
    ref_ = registry().resolve(plugin, "", RL_PLUGIN_AGENT);
    who_ = "agent '" + std::string(ref_.descriptor->id) + "'";
    const std::string call = "rlhost.make_agent('" + plugin + "')";
    params_ = plugin_params(*ref_.descriptor, params, call);
    try {
      agent_ = host::create_agent(ref_, params_, obs_.space, act_.space, host_, seed);
    } catch (const host::ParamsRefused& e) {
      throw host::UsageError(call + ": the plugin refused its parameters or spaces: " + e.what());
    }
    o_.resize(obs_.space.size);
    a_.resize(act_.space.size);
    next_.resize(obs_.space.size);
  }

  void begin_episode(bool training) {
    if (in_episode_)
      throw CallOrderError(who_ + ": begin_episode() inside an episode; call end_episode() first");
    rl_error_t err{};
    host::require_ok(agent().begin_episode(agent_.get(), training, &err), err, who_,
                     "begin_episode");
    in_episode_ = true;
    training_ = training;
    acted_ = false;
  }

  py::object act(py::handle observation, bool explore) {
    if (!in_episode_)
      throw CallOrderError(who_ + ": act() outside an episode; call begin_episode() first");
    if (training_ && acted_)
      throw CallOrderError(who_ + ": act() twice in a training episode without observe() between");
    read_value(observation, obs_.space, o_.data(), who_, "observation");
    rl_error_t err{};
    host::require_ok(
        agent().act(agent_.get(), o_.data(), o_.size(), explore, a_.data(), a_.size(), &err), err,
        who_, "act");
    if (!rl_space_contains(&act_.space, a_.data()))
      throw host::PluginError(who_ + " returned the action " + value_text(act_.space, a_.data()) +
                              ", outside the action space " + host::describe_space(act_.space));
    acted_ = true;
    if (act_.space.kind == RL_SPACE_DISCRETE) return py::int_(static_cast<int64_t>(a_[0]));
    std::vector<py::ssize_t> shape(act_.space.shape, act_.space.shape + act_.space.rank);
    py::array_t<double> out(shape);
    std::copy(a_.begin(), a_.end(), out.mutable_data());
    return out;
  }

  // The transition of the last act: its action (as act returned it), the
  // reward and the next observation.
  void observe(py::handle action, double reward, py::handle next_observation, bool terminated,
               bool truncated) {
    if (!in_episode_ || !training_)
      throw CallOrderError(who_ +
                           ": observe() outside a training episode (begin_episode(training=True))");
    if (!acted_) throw CallOrderError(who_ + ": observe() without an act() before it");
    std::vector<double> taken(act_.space.size);
    read_action(action, act_.space, taken.data(), who_);
    if (taken != a_)
      throw py::value_error(who_ + ": observe() must report the action act() returned (" +
                            value_text(act_.space, a_.data()) + "), not " +
                            value_text(act_.space, taken.data()));
    if (!std::isfinite(reward))
      throw py::value_error(who_ + ": observe(): the reward must be finite");
    read_value(next_observation, obs_.space, next_.data(), who_, "observation");
    rl_transition_t t{};
    t.action = a_.data();
    t.action_length = a_.size();
    t.reward = reward;
    t.next_observation = next_.data();
    t.observation_length = next_.size();
    t.terminated = terminated;
    t.truncated = truncated && !terminated;
    rl_error_t err{};
    host::require_ok(agent().observe(agent_.get(), &t, &err), err, who_, "observe");
    acted_ = false;
  }

  void end_episode(const std::string& reason) {
    if (!in_episode_) throw CallOrderError(who_ + ": end_episode() outside an episode");
    uint32_t r;
    if (reason == "terminated")
      r = RL_EPISODE_TERMINATED;
    else if (reason == "truncated")
      r = RL_EPISODE_TRUNCATED;
    else if (reason == "time_limit")
      r = RL_EPISODE_TIME_LIMIT;
    else if (reason == "aborted")
      r = RL_EPISODE_ABORTED;
    else
      throw py::value_error(who_ + ": end_episode(reason=" + reason +
                            "): allowed are terminated, truncated, time_limit, aborted");
    rl_error_t err{};
    in_episode_ = false;
    host::require_ok(agent().end_episode(agent_.get(), r, &err), err, who_, "end_episode");
  }

  py::bytes state() {
    const auto* ext = host::find_extension<rl_agent_state_t>(agent());
    if (!ext) throw py::value_error(who_ + " cannot save its state (no " RL_EXT_AGENT_STATE ")");
    if (in_episode_)
      throw CallOrderError(who_ + ": state() inside an episode; agents save between episodes");
    std::string out;
    rl_ostream_t s{&out, &append};
    rl_error_t err{};
    host::require_ok(ext->save(agent_.get(), &s, &err), err, who_, "state save");
    return py::bytes(out);
  }

  void load_state(const py::bytes& data) {
    const auto* ext = host::find_extension<rl_agent_state_t>(agent());
    if (!ext) throw py::value_error(who_ + " cannot load a state (no " RL_EXT_AGENT_STATE ")");
    if (in_episode_) throw CallOrderError(who_ + ": load_state() inside an episode");
    const std::string bytes = data;
    Input in{&bytes};
    rl_istream_t s{&in, &take};
    rl_error_t err{};
    const rl_status_t status = ext->load(agent_.get(), &s, &err);
    if (status != RL_STATUS_OK) {
      agent_.reset();  // after a failed load the instance may only be destroyed
      host::throw_status(status, err, who_, "state load");
    }
  }

  py::dict metrics() {
    py::dict d;
    const auto* ext = host::find_extension<rl_agent_metrics_t>(agent());
    if (!ext) return d;
    std::vector<rl_metric_t> out(8);
    size_t count = 0;
    rl_error_t err{};
    const rl_agent_t* a = agent_.get();
    host::require_ok(
        host::read_counted(out, count, err,
                           [&](rl_metric_t* m, size_t capacity, size_t* n, rl_error_t* e) {
                             return ext->metrics(a, m, capacity, n, e);
                           }),
        err, who_, "metrics");
    for (size_t i = 0; i < count; ++i) d[out[i].name] = out[i].value;
    return d;
  }

  std::string id() const { return ref_.descriptor->id; }

 private:
  const rl_agent_t& agent() const {
    if (!agent_) throw CallOrderError(who_ + ": the agent is unusable after a failed load_state()");
    return *agent_;
  }

  OwnedSpace obs_, act_;
  host::PluginRef ref_;
  std::string who_;
  host::ParamSet params_;
  host::HostServices host_;
  host::AgentHandle agent_;
  std::vector<double> o_, a_, next_;
  bool in_episode_ = false, training_ = false, acted_ = false;
};

}  // namespace

void bind_agent(py::module_& m) {
  py::class_<PyAgent>(m, "Agent")
      .def(py::init<const std::string&, const py::dict&, const py::dict&, uint64_t,
                    const py::dict&>(),
           py::arg("plugin"), py::arg("observation_space"), py::arg("action_space"),
           py::arg("seed"), py::arg("params"))
      .def("begin_episode", &PyAgent::begin_episode, py::arg("training") = true)
      .def("act", &PyAgent::act, py::arg("observation"), py::arg("explore") = true)
      .def("observe", &PyAgent::observe, py::arg("action"), py::arg("reward"),
           py::arg("next_observation"), py::arg("terminated"), py::arg("truncated"))
      .def("end_episode", &PyAgent::end_episode, py::arg("reason"))
      .def("state", &PyAgent::state)
      .def("load_state", &PyAgent::load_state, py::arg("state"))
      .def("metrics", &PyAgent::metrics)
      .def_property_readonly("id", &PyAgent::id);
  m.def(
      "derive_seed",
      [](uint64_t seed, const std::string& label) { return host::derive(seed, label); },
      py::arg("seed"), py::arg("label"));
}

}  // namespace rl::python
