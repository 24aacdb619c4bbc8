#include "wire.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <ctime>
#include <rl/host/validate.hpp>

namespace rl::isolation::wire {

// ------------------------------------------------------------ params

void encode_params(Encoder& e, const rl_params_t& params) {
  e.u32(static_cast<uint32_t>(params.count));
  for (size_t i = 0; i < params.count; ++i) {
    const rl_param_value_t& v = params.items[i];
    e.cstr(v.name);
    e.u32(v.type);
    switch (v.type) {
      case RL_PARAM_BOOL:
      case RL_PARAM_INT:
        e.pod(v.integer);
        break;
      case RL_PARAM_REAL:
        e.f64(v.real);
        break;
      case RL_PARAM_STRING:
        e.str(v.string.ptr, v.string.len);
        break;
      case RL_PARAM_INT_LIST:
        e.u32(static_cast<uint32_t>(v.count));
        for (size_t k = 0; k < v.count; ++k) e.pod(v.ints[k]);
        break;
      case RL_PARAM_REAL_LIST:
        e.u32(static_cast<uint32_t>(v.count));
        e.u64(v.columns);
        for (size_t k = 0; k < v.count; ++k) e.f64(v.reals[k]);
        break;
      case RL_PARAM_STRING_LIST:
        e.u32(static_cast<uint32_t>(v.count));
        for (size_t k = 0; k < v.count; ++k) e.str(v.strings[k].ptr, v.strings[k].len);
        break;
      default:
        throw std::invalid_argument("parameter '" + std::string(v.name ? v.name : "?") +
                                    "' has unknown type " + std::to_string(v.type));
    }
  }
}

void decode_params(const std::vector<uint8_t>& bytes, ParamsStorage& s) {
  Decoder d(bytes.data(), bytes.size());
  const uint32_t n = d.count(4096);
  s.names.resize(n);
  s.strings.resize(n);
  s.ints.resize(n);
  s.reals.resize(n);
  s.string_lists.resize(n);
  s.string_views.resize(n);
  s.items.assign(n, rl_param_value_t{});
  for (uint32_t i = 0; i < n; ++i) {
    rl_param_value_t& v = s.items[i];
    if (!d.optional_str(s.names[i])) throw DecodeError("parameter without a name");
    v.type = d.u32();
    switch (v.type) {
      case RL_PARAM_BOOL:
      case RL_PARAM_INT:
        v.integer = d.pod<int64_t>();
        break;
      case RL_PARAM_REAL:
        v.real = d.f64();
        break;
      case RL_PARAM_STRING:
        s.strings[i] = d.str();
        break;
      case RL_PARAM_INT_LIST: {
        const uint32_t c = d.count();
        for (uint32_t k = 0; k < c; ++k) s.ints[i].push_back(d.pod<int64_t>());
        v.count = c;
        break;
      }
      case RL_PARAM_REAL_LIST: {
        const uint32_t c = d.count();
        v.columns = d.u64();
        for (uint32_t k = 0; k < c; ++k) s.reals[i].push_back(d.f64());
        v.count = c;
        break;
      }
      case RL_PARAM_STRING_LIST: {
        const uint32_t c = d.count();
        for (uint32_t k = 0; k < c; ++k) s.string_lists[i].push_back(d.str());
        v.count = c;
        break;
      }
      default:
        throw DecodeError("unknown parameter type");
    }
  }
  d.expect_done();
  // Point the views at the storage only now that no vector grows any more.
  for (uint32_t i = 0; i < n; ++i) {
    rl_param_value_t& v = s.items[i];
    v.name = s.names[i].c_str();
    v.string = {s.strings[i].data(), s.strings[i].size()};
    v.ints = s.ints[i].data();
    v.reals = s.reals[i].data();
    for (const auto& str : s.string_lists[i]) s.string_views[i].push_back({str.data(), str.size()});
    v.strings = s.string_views[i].data();
  }
  s.view = {s.items.data(), s.items.size()};
}

// ------------------------------------------------------------ spaces

void check_space(const rl_space_t& s, const char* what) {
  const std::string w(what);
  if (s.kind == RL_SPACE_DISCRETE) {
    if (s.n == 0 || s.size != 1)
      throw std::invalid_argument(w + ": a discrete space needs n >= 1 and size 1");
    return;
  }
  if (s.kind != RL_SPACE_BOX)
    throw std::invalid_argument(w + ": unknown space kind " + std::to_string(s.kind));
  if (s.rank == 0 || s.rank > RL_SPACE_MAX_RANK)
    throw std::invalid_argument(w + ": box rank must be 1 to 4");
  uint64_t size = 1;
  for (uint32_t i = 0; i < s.rank; ++i) size *= s.shape[i];
  if (size == 0 || size != s.size || size > (1u << 24))
    throw std::invalid_argument(w + ": box size must be the product of its shape (1 to 2^24)");
  if (s.low == nullptr || s.high == nullptr)
    throw std::invalid_argument(w + ": box without bounds");
}

void encode_space(Encoder& e, const rl_space_t& s) {
  e.u32(s.kind);
  e.u32(s.rank);
  e.u64(s.n);
  for (auto d : s.shape) e.u64(d);
  e.u64(s.size);
  if (s.kind == RL_SPACE_BOX)
    for (uint64_t i = 0; i < s.size; ++i) {
      e.f64(s.low[i]);
      e.f64(s.high[i]);
    }
}

void decode_space(const std::vector<uint8_t>& bytes, SpaceStorage& out) {
  Decoder d(bytes.data(), bytes.size());
  rl_space_t s{};
  s.kind = d.u32();
  s.rank = d.u32();
  s.n = d.u64();
  for (auto& x : s.shape) x = d.u64();
  s.size = d.u64();
  if (s.kind == RL_SPACE_BOX) {
    if (s.size > (1u << 24)) throw DecodeError("box too large");
    for (uint64_t i = 0; i < s.size; ++i) {
      out.low.push_back(d.f64());
      out.high.push_back(d.f64());
    }
    s.low = out.low.data();
    s.high = out.high.data();
  }
  d.expect_done();
  out.view = s;
}

// ------------------------------------------------------------ config

std::vector<uint8_t> encode_config(const Config& c) {
  Encoder e;
  e.u32(static_cast<uint32_t>(c.mode));
  e.str(c.agent_id);
  e.u64(c.seed);
  e.pod(c.limits);
  e.u32(c.uid);
  e.u64(c.shm_size);
  e.str(reinterpret_cast<const char*>(c.params.data()), c.params.size());
  e.str(reinterpret_cast<const char*>(c.observation_space.data()), c.observation_space.size());
  e.str(reinterpret_cast<const char*>(c.action_space.data()), c.action_space.size());
  e.str(reinterpret_cast<const char*>(c.env_model.data()), c.env_model.size());
  return e.bytes();
}

namespace {
std::vector<uint8_t> blob(Decoder& d) { return d.bytes(kMaxFrame); }
}  // namespace

Config decode_config(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  Config c;
  const uint32_t mode = d.u32();
  if (mode > 1) throw DecodeError("bad mode");
  c.mode = static_cast<Mode>(mode);
  c.agent_id = d.str();
  c.seed = d.u64();
  c.limits = d.pod<Limits>();
  c.uid = d.u32();
  c.shm_size = d.u64();
  c.params = blob(d);
  c.observation_space = blob(d);
  c.action_space = blob(d);
  c.env_model = blob(d);
  d.expect_done();
  return c;
}

// ------------------------------------------------------- env model

std::string check_outcomes(std::span<const rl_model_outcome_t> outcomes, uint64_t states) {
  if (outcomes.empty()) return "no outcomes (the probabilities must sum to 1)";
  double sum = 0;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const rl_model_outcome_t& o = outcomes[i];
    const std::string which = "outcome " + std::to_string(i) + ": ";
    if (!std::isfinite(o.probability) || o.probability < 0 || o.probability > 1)
      return which + "probability " + std::to_string(o.probability) + " is not in [0, 1]";
    if (!std::isfinite(o.reward))
      return which + "reward " + std::to_string(o.reward) + " is not finite";
    if (o.next_state >= states)
      return which + "next state " + std::to_string(o.next_state) + " is not below the " +
             std::to_string(states) + " states";
    if (o.terminal > 1)
      return which + "terminal flag " + std::to_string(o.terminal) + " is not 0 or 1";
    sum += o.probability;
  }
  if (std::fabs(sum - 1) > RL_MODEL_PROBABILITY_TOLERANCE)
    return "the probabilities sum to " + std::to_string(sum) + ", not 1";
  return {};
}

std::vector<uint8_t> encode_env_model(const EnvModel& m) {
  Encoder e;
  e.u64(m.states);
  e.u64(m.actions);
  for (uint64_t i = 0; i < m.states * m.actions; ++i) {
    e.u32(static_cast<uint32_t>(m.begin[i + 1] - m.begin[i]));
    for (uint64_t k = m.begin[i]; k < m.begin[i + 1]; ++k) {
      const rl_model_outcome_t& o = m.outcomes[k];
      e.f64(o.probability);
      e.u64(o.next_state);
      e.f64(o.reward);
      e.u32(o.terminal);
    }
  }
  return e.bytes();
}

EnvModel decode_env_model(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  EnvModel m;
  m.states = d.u64();
  m.actions = d.u64();
  if (m.states == 0 || m.actions == 0) throw DecodeError("a model without states or actions");
  // Every (s, a) takes at least a count and one outcome: a size that cannot
  // fit the bytes is rejected before anything is allocated for it.
  const uint64_t left = size - kModelHeaderBytes;
  if (m.states > left || m.actions > left / m.states ||
      m.states * m.actions > left / (kModelPairBytes + kModelOutcomeBytes))
    throw DecodeError("a model of " + std::to_string(m.states) + " states and " +
                      std::to_string(m.actions) + " actions does not fit in " +
                      std::to_string(size) + " bytes");
  const uint64_t pairs = m.states * m.actions;
  m.begin.reserve(pairs + 1);
  m.begin.push_back(0);
  for (uint64_t i = 0; i < pairs; ++i) {
    const uint32_t n = d.u32();
    if (n == 0 || n > left / kModelOutcomeBytes)
      throw DecodeError("bad outcome count " + std::to_string(n));
    for (uint32_t k = 0; k < n; ++k) {
      rl_model_outcome_t o{};
      o.probability = d.f64();
      o.next_state = d.u64();
      o.reward = d.f64();
      const uint32_t terminal = d.u32();
      if (terminal > 1)
        throw DecodeError("terminal flag " + std::to_string(terminal) + " is not 0 or 1");
      o.terminal = static_cast<uint8_t>(terminal);
      m.outcomes.push_back(o);
    }
    m.begin.push_back(m.outcomes.size());
    const std::string bad = check_outcomes(m.at(i / m.actions, i % m.actions), m.states);
    if (!bad.empty())
      throw DecodeError("state " + std::to_string(i / m.actions) + ", action " +
                        std::to_string(i % m.actions) + ": " + bad);
  }
  d.expect_done();
  return m;
}

// ------------------------------------------------------- worker replies

std::vector<uint8_t> encode_protections(const std::vector<std::string>& list) {
  Encoder e;
  e.u32(static_cast<uint32_t>(list.size()));
  for (const auto& s : list) e.str(s);
  return e.bytes();
}

std::vector<std::string> decode_protections(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  std::vector<std::string> out(d.count(256));
  for (auto& s : out) s = d.str();
  d.expect_done();
  return out;
}

std::vector<uint8_t> encode_loaded(const Loaded& l) {
  Encoder e;
  e.u32(l.ok);
  e.str(l.message);
  e.pod(l.abi_version);
  e.u32(static_cast<uint32_t>(l.descriptors.size()));
  for (const auto& di : l.descriptors) {
    e.pod(di.abi_version);
    e.str(di.id);
    e.str(di.name);
    e.str(di.version);
    e.str(di.description);
    e.u32(di.kind);
    e.u32(static_cast<uint32_t>(di.params.size()));
    for (const auto& p : di.params) {
      e.str(p.name);
      e.u32(p.type);
      e.u32(p.flags);
      e.f64(p.min);
      e.f64(p.max);
      e.u32(p.has_default);
      e.str(p.default_value);
      e.u32(static_cast<uint32_t>(p.choices.size()));
      for (const auto& c : p.choices) e.str(c);
      e.str(p.doc);
    }
  }
  return e.bytes();
}

Loaded decode_loaded(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  Loaded l;
  const uint32_t ok = d.u32();
  if (ok > 1) throw DecodeError("bad flag");
  l.ok = ok == 1;
  l.message = d.str();
  l.abi_version = d.pod<rl_version_t>();
  l.descriptors.resize(d.count(4096));
  for (auto& di : l.descriptors) {
    di.abi_version = d.pod<rl_version_t>();
    di.id = d.str();
    di.name = d.str();
    di.version = d.str();
    di.description = d.str();
    di.kind = d.u32();
    if (di.kind > RL_PLUGIN_AGENT) throw DecodeError("descriptor of unknown kind");
    di.params.resize(d.count(4096));
    for (auto& p : di.params) {
      p.name = d.str();
      p.type = d.u32();
      if (p.type > RL_PARAM_STRING_LIST) throw DecodeError("parameter of unknown type");
      p.flags = d.u32();
      p.min = d.f64();
      p.max = d.f64();
      const uint32_t has = d.u32();
      if (has > 1) throw DecodeError("bad flag");
      p.has_default = has == 1;
      p.default_value = d.str();
      p.choices.resize(d.count(4096));
      for (auto& c : p.choices) c = d.str();
      p.doc = d.str();
    }
  }
  d.expect_done();
  return l;
}

namespace {
// A status the ABI does not define is the plugin's error, not a breach of
// the protocol: it means RL_STATUS_INTERNAL (plugin.h), and the message says
// what came back.
void note_unknown_status(uint32_t& status, std::string& message) {
  if (host::validate::known_status(static_cast<rl_status_t>(status))) return;
  message = host::validate::unknown_status_note(static_cast<int32_t>(status)) +
            (message.empty() ? std::string() : ": " + message);
  host::validate::truncate_utf8(message, RL_ERROR_MESSAGE_CAPACITY - 1);
  status = RL_STATUS_INTERNAL;
}
}  // namespace

std::vector<uint8_t> encode_created(const Created& c) {
  Encoder e;
  e.u32(c.status);
  e.str(c.message);
  e.u32(c.extensions);
  e.u32(c.asked_for_model);
  return e.bytes();
}

Created decode_created(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  Created c;
  c.status = d.u32();
  c.message = d.str();
  note_unknown_status(c.status, c.message);
  c.extensions = d.u32();
  if (c.extensions > (kHasState | kHasMetrics | kHasValues))
    throw DecodeError("unknown extension bits");
  const uint32_t asked = d.u32();
  if (asked > 1) throw DecodeError("bad flag");
  c.asked_for_model = asked == 1;
  d.expect_done();
  return c;
}

namespace {
void bytes_out(Encoder& e, const std::vector<uint8_t>& b) {
  e.str(reinterpret_cast<const char*>(b.data()), b.size());
}
std::vector<uint8_t> bytes_in(Decoder& d, uint32_t max) { return d.bytes(max); }
}  // namespace

std::vector<uint8_t> encode_ext_request(const ExtRequest& r) {
  Encoder e;
  e.u32(static_cast<uint32_t>(r.kind));
  bytes_out(e, r.data);
  return e.bytes();
}

ExtRequest decode_ext_request(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  ExtRequest r;
  const uint32_t kind = d.u32();
  if (kind < 1 || kind > 4) throw DecodeError("unknown extension call");
  r.kind = static_cast<Ext>(kind);
  r.data = bytes_in(d, kMaxState);
  d.expect_done();
  return r;
}

std::vector<uint8_t> encode_ext_reply(const ExtReply& r) {
  Encoder e;
  e.u32(r.status);
  e.str(r.message);
  e.u32(static_cast<uint32_t>(r.metrics.size()));
  for (const auto& [name, value] : r.metrics) {
    e.str(name);
    e.f64(value);
  }
  bytes_out(e, r.data);
  e.u32(static_cast<uint32_t>(r.values.size()));
  for (double v : r.values) e.f64(v);
  e.u32(static_cast<uint32_t>(r.greedy.size()));
  for (int64_t a : r.greedy) e.pod(a);
  return e.bytes();
}

ExtReply decode_ext_reply(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  ExtReply r;
  r.status = d.u32();
  r.message = d.str();
  if (r.message.size() >= RL_ERROR_MESSAGE_CAPACITY) throw DecodeError("error message too long");
  note_unknown_status(r.status, r.message);
  const uint32_t n = d.count(kMaxMetrics);
  for (uint32_t i = 0; i < n; ++i) {
    std::string name = d.str();
    if (name.empty() || name.size() > kMaxMetricName || name.find('\0') != std::string::npos)
      throw DecodeError("metric name empty, too long or with a NUL");
    r.metrics.emplace_back(std::move(name), d.f64());
  }
  r.data = bytes_in(d, kMaxState);
  const uint32_t states = d.count(kMaxValues);
  for (uint32_t i = 0; i < states; ++i) r.values.push_back(d.f64());
  if (d.count(kMaxValues) != states)
    throw DecodeError("as many greedy actions as values are needed");
  for (uint32_t i = 0; i < states; ++i) r.greedy.push_back(d.pod<int64_t>());
  d.expect_done();
  return r;
}

std::vector<uint8_t> encode_exit_report(const ExitReport& r) {
  Encoder e;
  e.u32(r.exited);
  e.pod(r.code);
  e.pod(r.signal);
  e.f64(r.cpu_seconds);
  e.u64(r.peak_rss_bytes);
  e.u64(r.output_bytes);
  e.u32(r.output_exceeded);
  e.pod(r.violation_syscall);
  e.str(r.output_tail);
  return e.bytes();
}

ExitReport decode_exit_report(const uint8_t* data, size_t size) {
  Decoder d(data, size);
  ExitReport r;
  r.exited = d.u32() != 0;
  r.code = d.pod<int32_t>();
  r.signal = d.pod<int32_t>();
  r.cpu_seconds = d.f64();
  r.peak_rss_bytes = d.u64();
  r.output_bytes = d.u64();
  r.output_exceeded = d.u32() != 0;
  r.violation_syscall = d.pod<int32_t>();
  r.output_tail = d.str();
  d.expect_done();
  return r;
}

// ------------------------------------------------------------ frames

namespace {
int64_t now_ns() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1000000000LL + t.tv_nsec;
}

bool write_all(int fd, const void* data, size_t n) {
  const auto* p = static_cast<const uint8_t*>(data);
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// 1 ok, 0 EOF, -1 error, -2 timeout
int read_all(int fd, void* data, size_t n, int64_t deadline_ns) {
  auto* p = static_cast<uint8_t*>(data);
  while (n > 0) {
    if (deadline_ns != 0) {
      const int64_t left = deadline_ns - now_ns();
      if (left <= 0) return -2;
      pollfd pf{fd, POLLIN, 0};
      const int r = ::poll(&pf, 1, static_cast<int>(left / 1000000 + 1));
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) return -1;
      if (r == 0) continue;
    }
    const ssize_t got = ::read(fd, p, n);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return -1;
    if (got == 0) return 0;
    p += got;
    n -= static_cast<size_t>(got);
  }
  return 1;
}
}  // namespace

bool send_frame(int fd, Msg type, const std::vector<uint8_t>& payload) {
  const uint32_t header[2] = {static_cast<uint32_t>(type), static_cast<uint32_t>(payload.size())};
  return write_all(fd, header, sizeof header) && write_all(fd, payload.data(), payload.size());
}

int recv_frame(int fd, Msg& type, std::vector<uint8_t>& payload, int64_t deadline_ns) {
  uint32_t header[2];
  int r = read_all(fd, header, sizeof header, deadline_ns);
  if (r != 1) return r;
  if (header[1] > kMaxFrame) return -1;
  type = static_cast<Msg>(header[0]);
  payload.resize(header[1]);
  r = read_all(fd, payload.data(), payload.size(), deadline_ns);
  return r == 0 ? -1 : r;
}

// ------------------------------------------------------------ replies

Reply check_reply(const ReplyBytes& c, uint32_t expected_call) {
  if (c.call != expected_call)
    throw DecodeError("reply to call " + std::to_string(c.call) + " where call " +
                      std::to_string(expected_call) + " was expected");
  Reply r;
  r.status = c.status;
  if (r.status == RL_STATUS_OK) return r;
  const void* nul = std::memchr(c.message, '\0', sizeof c.message);
  if (nul == nullptr) throw DecodeError("error message not NUL-terminated");
  r.message.assign(c.message, static_cast<const char*>(nul));
  note_unknown_status(r.status, r.message);
  return r;
}

std::string check_action(const double* a, const rl_space_t& s) {
  if (s.kind == RL_SPACE_DISCRETE) {
    const double x = a[0];
    if (!std::isfinite(x)) return "the action is " + std::to_string(x) + ", not a finite number";
    if (x < 0 || x >= static_cast<double>(s.n) || x != std::floor(x))
      return "the action " + std::to_string(x) + " is not an integer in [0, " +
             std::to_string(s.n) + ")";
    return {};
  }
  for (uint64_t i = 0; i < s.size; ++i) {
    if (!std::isfinite(a[i]))
      return "action element " + std::to_string(i) + " is " + std::to_string(a[i]) +
             ", not a finite number";
    if (a[i] < s.low[i] || a[i] > s.high[i])
      return "action element " + std::to_string(i) + " = " + std::to_string(a[i]) +
             " lies outside [" + std::to_string(s.low[i]) + ", " + std::to_string(s.high[i]) + "]";
  }
  return {};
}

std::string check_tabular_values(const std::vector<double>& values,
                                 const std::vector<int64_t>& greedy, const rl_space_t& s) {
  if (values.size() != greedy.size())
    return std::to_string(values.size()) + " values but " + std::to_string(greedy.size()) +
           " greedy actions";
  if (values.size() > kMaxValues)
    return std::to_string(values.size()) + " states, more than the " + std::to_string(kMaxValues) +
           " allowed";
  if (s.kind != RL_SPACE_DISCRETE) return "greedy actions need a discrete action space";
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      return "the value of state " + std::to_string(i) + " is " + std::to_string(values[i]) +
             ", not a finite number";
    if (greedy[i] < 0 || static_cast<uint64_t>(greedy[i]) >= s.n)
      return "the greedy action of state " + std::to_string(i) + " is " +
             std::to_string(greedy[i]) + ", outside the action space [0, " + std::to_string(s.n) +
             ")";
  }
  return {};
}

}  // namespace rl::isolation::wire
