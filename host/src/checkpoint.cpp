#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <rl/host/calls.hpp>
#include <rl/host/checkpoint.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/results.hpp>
#include <rl/host/status.hpp>
#include <rl/sdk/streams.hpp>

namespace fs = std::filesystem;

namespace rl::host {

namespace {

constexpr char kMagic[] = "rlhost-checkpoint/2";

class Writer {
 public:
  template <class T>
  void pod(const T& x) {
    out_.append(reinterpret_cast<const char*>(&x), sizeof x);
  }
  void text(const std::string& s) {
    pod<uint64_t>(s.size());
    out_ += s;
  }
  void raw(const char* p, size_t n) { out_.append(p, n); }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& in, const std::string& file) : in_(in), file_(file) {}
  template <class T>
  T pod() {
    need(sizeof(T));
    T x;
    std::memcpy(&x, in_.data() + at_, sizeof x);
    at_ += sizeof x;
    return x;
  }
  std::string text() {
    const auto n = pod<uint64_t>();
    need(n);
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  void skip(size_t n) { at_ += n; }
  void finish() const {
    if (at_ != in_.size())
      throw UsageError(file_ + ": " + std::to_string(in_.size() - at_) +
                       " unexpected bytes after the checkpoint");
  }

 private:
  void need(uint64_t n) const {
    if (n > in_.size() - at_)
      throw UsageError(file_ + ": the checkpoint is cut short (" + std::to_string(in_.size()) +
                       " bytes); it cannot be resumed");
  }
  const std::string& in_;
  const std::string& file_;
  size_t at_ = 0;
};

}  // namespace

std::string checkpoint_path(const std::string& run_dir) {
  return (fs::path(run_dir) / "checkpoint.bin").string();
}

namespace {

std::string records_path(const std::string& run_dir) {
  return (fs::path(run_dir) / "checkpoint-episodes.bin").string();
}

void write_record(Writer& w, const EpisodeRecord& e) {
  w.pod(e.index);
  w.pod(e.steps);
  w.pod(e.episode_return);
  for (double m : e.metrics) w.pod(m);
  w.pod(e.end);
  w.pod(e.total_steps);
  w.pod(e.wall_seconds);
  for (double m : e.agent_metrics) w.pod(m);
}

EpisodeRecord read_record(Reader& r, uint64_t metrics, uint64_t agent_metrics) {
  EpisodeRecord e{true, 0, 0, 0.0, {}, RL_EPISODE_TIME_LIMIT, 0, 0.0, {}};
  e.index = r.pod<int64_t>();
  e.steps = r.pod<int64_t>();
  e.episode_return = r.pod<double>();
  for (uint64_t k = 0; k < metrics; ++k) e.metrics.push_back(r.pod<double>());
  e.end = r.pod<uint32_t>();
  e.total_steps = r.pod<int64_t>();
  e.wall_seconds = r.pod<double>();
  for (uint64_t k = 0; k < agent_metrics; ++k) e.agent_metrics.push_back(r.pod<double>());
  return e;
}

}  // namespace

void write_checkpoint(const std::string& run_dir, const TrainCheckpoint& c,
                      const std::vector<EpisodeRecord>& episodes, size_t first_new) {
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec) throw UsageError("cannot create the output folder '" + run_dir + "': " + ec.message());
  Writer records;
  for (size_t i = first_new; i < episodes.size(); ++i) write_record(records, episodes[i]);
  const std::string path = records_path(run_dir);
  {
    std::ofstream out(path, std::ios::binary | (first_new == 0 ? std::ios::trunc : std::ios::app));
    out << records.take();
    out.flush();
    if (!out) throw UsageError("cannot write '" + path + "'");
  }
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  for (const auto* s : {&c.env_id, &c.agent_id, &c.env_params, &c.agent_params}) w.text(*s);
  w.pod(c.seed);
  w.pod(c.next_episode);
  w.pod(c.steps);
  w.pod(c.wall_seconds);
  w.pod<uint64_t>(episodes.size());
  w.pod<uint64_t>(episodes.empty() ? 0 : episodes.front().metrics.size());
  w.pod<uint64_t>(episodes.empty() ? 0 : episodes.front().agent_metrics.size());
  w.text(c.agent_state);
  write_file_atomic(checkpoint_path(run_dir), w.take());
}

std::optional<TrainCheckpoint> read_checkpoint(const std::string& run_dir) {
  const std::string file = checkpoint_path(run_dir);
  if (!fs::exists(file)) return std::nullopt;
  const std::string bytes = read_file(file);
  if (bytes.rfind("rlhost-checkpoint/", 0) == 0 &&
      bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw UsageError(file + ": written by another version of rlhost (its format is not " + kMagic +
                     "); it cannot be resumed");
  if (bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw UsageError(file + ": not an rlhost checkpoint (it does not start with " + kMagic + ")");
  Reader r(bytes, file);
  r.skip(sizeof kMagic);
  TrainCheckpoint c;
  for (auto* s : {&c.env_id, &c.agent_id, &c.env_params, &c.agent_params}) *s = r.text();
  c.seed = r.pod<uint64_t>();
  c.next_episode = r.pod<int64_t>();
  c.steps = r.pod<int64_t>();
  c.wall_seconds = r.pod<double>();
  const auto count = r.pod<uint64_t>();
  const auto metrics = r.pod<uint64_t>();
  const auto agent_metrics = r.pod<uint64_t>();
  c.agent_state = r.text();
  r.finish();

  const std::string records_file = records_path(run_dir);
  const std::string record_bytes = read_file(records_file);
  Reader rr(record_bytes, records_file);
  for (uint64_t i = 0; i < count; ++i)
    c.episodes.push_back(read_record(rr, metrics, agent_metrics));
  return c;
}

std::string save_agent_state(const rl_agent_t* agent, const std::string& who) {
  const auto* ext = find_extension<rl_agent_state_t>(*agent);
  if (ext == nullptr)
    throw UsageError(who + " cannot be checkpointed: it has no state extension (" RL_EXT_AGENT_STATE
                           ")");
  std::string bytes;
  rl::sdk::StringSink out(bytes);
  rl_error_t err{};
  require_ok(ext->save(agent, out.stream(), &err), err, who, "save state");
  return bytes;
}

void load_agent_state(const rl_agent_t* agent, const std::string& bytes, const std::string& who) {
  const auto* ext = find_extension<rl_agent_state_t>(*agent);
  if (ext == nullptr)
    throw UsageError(who + " cannot be resumed: it has no state extension (" RL_EXT_AGENT_STATE
                           ")");
  rl::sdk::StringSource in(bytes);
  rl_error_t err{};
  require_ok(ext->load(agent, in.stream(), &err), err, who, "load state");
}

void write_invocation(const std::string& dir, const RunInvocation& inv) {
  nlohmann::ordered_json j;
  j["scenario"] = inv.scenario_path;
  j["scenario_text"] = inv.scenario_text;
  j["overrides"] = nlohmann::ordered_json::array();
  for (const auto& [k, v] : inv.overrides) j["overrides"].push_back({k, v});
  j["agent"] = inv.agent_override;
  j["checkpoint_every"] = inv.checkpoint_every;
  j["render"] = inv.render_episodes;
  j["isolate"] = inv.isolate;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the output folder '" + dir + "': " + ec.message());
  write_file_atomic((fs::path(dir) / "run.json").string(), j.dump(2) + "\n");
}

RunInvocation read_invocation(const std::string& dir) {
  const std::string path = (fs::path(dir) / "run.json").string();
  if (!fs::exists(path))
    throw UsageError("--resume " + dir +
                     ": no run.json there; only a run started with "
                     "--checkpoint-every N can be resumed");
  try {
    const auto j = nlohmann::json::parse(read_file(path));
    RunInvocation inv;
    inv.scenario_path = j.at("scenario").get<std::string>();
    inv.scenario_text = j.at("scenario_text").get<std::string>();
    for (const auto& o : j.at("overrides")) inv.overrides.emplace_back(o.at(0), o.at(1));
    inv.agent_override = j.at("agent").get<std::string>();
    inv.checkpoint_every = j.at("checkpoint_every").get<int64_t>();
    inv.render_episodes = j.at("render").get<int64_t>();
    inv.isolate = j.value("isolate", false);
    return inv;
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(path + ": not a run description written by rlhost (" + e.what() + ")");
  }
}

}  // namespace rl::host
