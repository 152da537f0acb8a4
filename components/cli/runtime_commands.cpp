// `ethoarena topic list|echo|hz` and `ethoarena component list`: thin wrappers over
// components/framework/runtime (introspection.hpp, heartbeat.hpp). Owned by the runtime area.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/interfaces/known_types.hpp"
#include "ethoarena/recording/recordable.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/introspection.hpp"
#include "ethoarena/runtime/serialized_writer.hpp"
#include "ethoarena/runtime/signals.hpp"
#include "ethoarena/runtime/type_registry.hpp"
#include "ethoarena/runtime/untyped_topic.hpp"

namespace ethoarena::cli {
namespace {
using namespace std::chrono;
namespace rt = ethoarena::runtime;

struct DdsOptions {
  std::optional<int> domain;
  double timeout_s = 1.5;
  bool json = false;
};

void add_dds_options(CLI::App& cmd, DdsOptions& o, double default_timeout,
                     const char* timeout_help) {
  o.timeout_s = default_timeout;
  cmd.add_option("--domain", o.domain, "DDS domain id (default: $ETHOARENA_DOMAIN, else 0)");
  cmd.add_option("--timeout", o.timeout_s, timeout_help)
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--json", o.json, "Machine-readable output (one JSON document or one per line)");
}

nanoseconds to_ns(double s) {
  return duration_cast<nanoseconds>(duration<double>(s));
}

using interfaces::known_types;

rt::Participant make_participant(const DdsOptions& o) {
  return rt::Participant(rt::DomainOptions{.domain_id = o.domain});
}

void topic_list(const DdsOptions& o, bool verbose) {
  const rt::SignalWatcher signals{nullptr};
  const rt::Participant participant = make_participant(o);
  const auto topics = rt::summarize(rt::discover_endpoints(participant, to_ns(o.timeout_s)));
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& t : topics) {
      j.push_back({{"topic", t.topic},
                   {"type", t.type},
                   {"writers", t.writers},
                   {"readers", t.readers},
                   {"qos", t.writer_qos ? rt::describe(*t.writer_qos) : std::string()}});
    }
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::size_t w = 5;
  std::size_t tw = 4;
  for (const auto& t : topics) {
    w = std::max(w, t.topic.size());
    tw = std::max(tw, t.type.size());
  }
  std::printf("%-*s  %-*s  %7s  %7s%s\n", static_cast<int>(w), "TOPIC", static_cast<int>(tw),
              "TYPE", "WRITERS", "READERS", verbose ? "  QOS (writer)" : "");
  for (const auto& t : topics) {
    std::printf("%-*s  %-*s  %7d  %7d%s\n", static_cast<int>(w), t.topic.c_str(),
                static_cast<int>(tw), t.type.c_str(), t.writers, t.readers,
                verbose && t.writer_qos ? ("  " + rt::describe(*t.writer_qos)).c_str() : "");
  }
  if (topics.empty())
    std::fprintf(stderr, "topic list: no topics seen in %.1f s on domain %d\n", o.timeout_s,
                 static_cast<int>(participant.domain_id()));
}

std::string guid_text(const dds_guid_t& g) {
  std::string out;
  for (std::size_t i = 0; i < sizeof g.v; ++i)
    out += fmt::format("{:02x}{}", g.v[i], i % 4 == 3 && i + 1 < sizeof g.v ? "." : "");
  return out;
}

// `topic info TOPIC`: its type, and every writer and reader with its QoS (as `ros2 topic info -v`).
int topic_info(const std::string& topic, const DdsOptions& o) {
  const rt::SignalWatcher signals{nullptr};
  const rt::Participant participant = make_participant(o);
  std::vector<rt::EndpointInfo> found;
  for (auto& e : rt::discover_endpoints(participant, to_ns(o.timeout_s))) {
    if (e.topic == topic) found.push_back(std::move(e));
  }
  if (found.empty()) {
    std::fprintf(stderr, "topic info: no writer or reader of '%s' seen in %.1f s on domain %d\n",
                 topic.c_str(), o.timeout_s, static_cast<int>(participant.domain_id()));
    return exit_code::kFailure;
  }
  std::set<std::string> types;
  for (const auto& e : found)
    types.insert(e.type);
  const auto count = [&](bool writer) {
    return std::count_if(found.begin(), found.end(),
                         [&](const rt::EndpointInfo& e) { return e.writer == writer; });
  };
  if (o.json) {
    nlohmann::json j{{"topic", topic}, {"types", types}};
    for (const bool writer : {true, false}) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& e : found) {
        if (e.writer == writer)
          list.push_back({{"participant", guid_text(e.participant)},
                          {"type", e.type},
                          {"qos", rt::describe(e.qos)}});
      }
      j[writer ? "writers" : "readers"] = list;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return exit_code::kOk;
  }
  std::printf("Topic: %s\nType: %s\nWriter count: %ld\nReader count: %ld\n", topic.c_str(),
              fmt::format("{}", fmt::join(types, ", ")).c_str(), static_cast<long>(count(true)),
              static_cast<long>(count(false)));
  if (types.size() > 1)
    std::printf("warning: the endpoints disagree on the type: they do not match each other\n");
  for (const bool writer : {true, false}) {
    for (const auto& e : found) {
      if (e.writer != writer) continue;
      std::printf("\n%s\n  participant %s\n  type %s\n  QoS %s\n", writer ? "Writer" : "Reader",
                  guid_text(e.participant).c_str(), e.type.c_str(), rt::describe(e.qos).c_str());
    }
  }
  return exit_code::kOk;
}

std::string instance_note(const dds_sample_info_t& info) {
  return info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED ? "disposed" : "no writers";
}

int topic_echo(const std::string& topic, const DdsOptions& o, long count, double duration_s,
               bool raw, bool quiet) {
  std::atomic<bool> stop{false};
  rt::SignalWatcher signals{[&stop](int) { stop = true; }};
  const rt::Participant participant = make_participant(o);
  const rt::TypeRegistry registry = raw ? rt::TypeRegistry{} : known_types();
  rt::GenericReader reader(participant, topic, registry, to_ns(o.timeout_s));
  if (!o.json && !quiet) {
    std::fprintf(stderr, "echo: %s [%s]%s, %s\n", topic.c_str(), reader.type_name().c_str(),
                 reader.known_type() ? "" : " (type not known here: serialized CDR shown)",
                 rt::describe(reader.qos()).c_str());
  }
  long printed = 0;
  const auto end =
      duration_s > 0 ? steady_clock::now() + to_ns(duration_s) : steady_clock::time_point::max();
  while (!stop && (count <= 0 || printed < count)) {
    for (const auto& s : reader.take()) {
      if (count > 0 && printed >= count) break;
      if (!s.valid) {
        if (o.json) {
          std::printf("%s\n", nlohmann::json{{"instance", instance_note(s.info)}}.dump().c_str());
        } else {
          std::printf("# instance %s\n", instance_note(s.info).c_str());
        }
        continue;
      }
      ++printed;
      if (s.json) {
        std::printf("%s\n", s.json->dump().c_str());
      } else if (o.json) {
        std::printf("%s\n",
                    nlohmann::json{{"cdr_bytes", s.cdr.size()},
                                   {"cdr_hex", rt::hex_dump(s.cdr.data(), s.cdr.size(), 4096)}}
                        .dump()
                        .c_str());
      } else {
        std::printf("[%zu bytes] %s\n", s.cdr.size(),
                    rt::hex_dump(s.cdr.data(), s.cdr.size()).c_str());
      }
    }
    std::fflush(stdout);
    const auto now = steady_clock::now();
    if (now >= end) break;
    (void)reader.wait_for_data(std::min<nanoseconds>(end - now, milliseconds(100)));
  }
  if (count > 0 && printed < count && !stop) {
    std::fprintf(stderr, "echo: %ld of %ld samples within %.1f s\n", printed, count, duration_s);
    return exit_code::kFailure;
  }
  return exit_code::kOk;
}

struct PubOptions {
  std::string type;
  double rate_hz = 1.0;
  long times = 1;
  double wait_matched_s = 5.0;
  double linger_s = 5.0;
};

// The topic's contract (type and QoS) from the topic tables, or for a topic they do not list the
// registered `--type` and a QoS to be copied from a reader of it (nullopt: not known yet).
struct PubTarget {
  const rt::RegisteredType* type = nullptr;
  std::optional<rt::QosSpec> qos;
};

PubTarget pub_target(const std::string& topic, const std::string& type_name,
                     const rt::TypeRegistry& registry) {
  const auto type_list = [&] { return fmt::format("{}", fmt::join(registry.names(), ", ")); };
  PubTarget t;
  for (const auto& entry : recording::recordable_topic_table()) {
    if (topic != entry.name) continue;
    const std::string own = entry.descriptor->m_typename;
    if (!type_name.empty() && type_name != own)
      throw Error(ErrorCategory::kUsage,
                  fmt::format("topic pub: topic '{}' has type {}, not {}", topic, own, type_name));
    t.type = registry.find(own);
    t.qos = entry.qos;
    break;
  }
  if (t.qos && t.type == nullptr)
    throw Error(ErrorCategory::kUsage,
                fmt::format("topic pub: the type of '{}' has no JSON fields here", topic));
  if (!t.qos) {
    if (type_name.empty())
      throw Error(ErrorCategory::kUsage,
                  fmt::format("topic pub: '{}' is none of ethoarena's topics: name its type with "
                              "--type (one of {})",
                              topic, type_list()));
    t.type = registry.find(type_name);
    if (t.type == nullptr)
      throw Error(ErrorCategory::kUsage,
                  fmt::format("topic pub: unknown type '{}' (known: {})", type_name, type_list()));
  }
  return t;
}

// `topic pub TOPIC JSON`: the sample is checked before anything joins DDS; the writer has the
// topic's QoS, waits (bounded) for a reader so that one sample is not lost, and for the readers'
// acknowledgements before it goes.
int topic_pub(const std::string& topic, const std::string& text, const PubOptions& p,
              const DdsOptions& o, bool quiet) {
  if (!std::isfinite(p.rate_hz) || p.rate_hz <= 0 || p.rate_hz > 10000)
    throw Error(ErrorCategory::kUsage, "topic pub: --rate must be in (0, 10000] Hz");
  if (p.times < 0) throw Error(ErrorCategory::kUsage, "topic pub: --times must be >= 0");
  for (const double s : {p.wait_matched_s, p.linger_s}) {
    if (!std::isfinite(s) || s < 0 || s > 3600)
      throw Error(ErrorCategory::kUsage,
                  "topic pub: --wait-matched and --linger must be in [0, 3600] seconds");
  }
  const rt::TypeRegistry registry = known_types();
  PubTarget target = pub_target(topic, p.type, registry);
  const std::string where = fmt::format("topic pub: {} sample", target.type->type_name);
  const rt::DynamicSample sample = [&] {
    const nlohmann::json j = rt::parse_bounded_json(text, where);
    try {
      return rt::sample_from_json(*target.type, j);
    } catch (const Error& e) {
      throw Error(e.category(), where + ": " + e.detail());
    }
  }();
  const std::string shown = target.type->to_json(sample.get()).dump();

  std::atomic<bool> stop{false};
  rt::SignalWatcher signals{[&stop](int) { stop = true; }};
  const rt::Participant participant = make_participant(o);
  if (!target.qos) {
    // Not one of ethoarena's topics: take the QoS of a reader already there (so it matches).
    const auto seen = rt::discover_endpoints(
        participant, to_ns(p.wait_matched_s), [&](const std::vector<rt::EndpointInfo>& es) {
          return std::any_of(es.begin(), es.end(), [&](const rt::EndpointInfo& e) {
            return e.topic == topic && !e.writer;
          });
        });
    for (const auto& e : seen) {
      if (e.topic == topic && !e.writer && !target.qos) target.qos = e.qos;
    }
    if (!target.qos) target.qos = rt::preset(rt::TopicKind::kState);
  }
  const rt::UntypedTopic dds_topic(participant, topic, *target.qos, *target.type->descriptor);
  rt::Qos qos(*target.qos);
  // Leaving does not dispose what was published (a state stays the last one written).
  dds_qset_writer_data_lifecycle(qos.get(), false);
  const rt::Entity writer(
      rt::dds_check(dds_create_writer(participant.handle(), dds_topic.handle(), qos.get(), nullptr),
                    "dds_create_writer(" + topic + ")"));
  if (!rt::wait_for_readers(std::vector<dds_entity_t>{writer.get()}, to_ns(p.wait_matched_s)) &&
      !quiet) {
    std::fprintf(stderr, "topic pub: no reader of '%s' matched within %.1f s; publishing anyway\n",
                 topic.c_str(), p.wait_matched_s);
  }
  const auto period = to_ns(1.0 / p.rate_hz);
  auto next = steady_clock::now();
  long sent = 0;
  while (!stop && (p.times == 0 || sent < p.times)) {
    rt::dds_check(dds_write(writer.get(), sample.get()), "dds_write(" + topic + ")");
    ++sent;
    if (!quiet) {
      std::printf("publishing #%ld: %s\n", sent, shown.c_str());
      std::fflush(stdout);
    }
    if (p.times != 0 && sent >= p.times) break;
    next += period;
    while (!stop && steady_clock::now() < next)
      std::this_thread::sleep_for(std::min<nanoseconds>(next - steady_clock::now(), 50ms));
  }
  // Reliable readers acknowledge what was written; best-effort ones are not waited for.
  if (dds_wait_for_acks(writer.get(), to_ns(p.linger_s).count()) == DDS_RETCODE_TIMEOUT && !quiet)
    std::fprintf(stderr, "topic pub: not every reader acknowledged within %.1f s\n", p.linger_s);
  return exit_code::kOk;
}

int topic_hz(const std::string& topic, const DdsOptions& o, double window_s, double duration_s) {
  std::atomic<bool> stop{false};
  rt::SignalWatcher signals{[&stop](int) { stop = true; }};
  const rt::Participant participant = make_participant(o);
  const rt::TypeRegistry registry = known_types();
  rt::GenericReader reader(participant, topic, registry, to_ns(o.timeout_s));
  const auto end =
      duration_s > 0 ? steady_clock::now() + to_ns(duration_s) : steady_clock::time_point::max();
  std::vector<double> gaps;
  std::optional<steady_clock::time_point> last;
  auto window_start = steady_clock::now();
  long total = 0;
  bool any_window = false;
  auto report = [&] {
    if (gaps.empty()) {
      if (o.json) {
        std::printf(
            "%s\n",
            nlohmann::json{{"topic", topic}, {"rate_hz", 0.0}, {"samples", 0}}.dump().c_str());
      } else {
        std::printf("no new samples\n");
      }
      return;
    }
    double sum = 0;
    for (const double g : gaps)
      sum += g;
    const double mean = sum / static_cast<double>(gaps.size());
    const auto [mn, mx] = std::minmax_element(gaps.begin(), gaps.end());
    // The gaps' standard deviation (population, as `ros2 topic hz` prints it).
    double sq = 0;
    for (const double g : gaps)
      sq += (g - mean) * (g - mean);
    const double sd = std::sqrt(sq / static_cast<double>(gaps.size()));
    if (o.json) {
      std::printf("%s\n", nlohmann::json{{"topic", topic},
                                         {"rate_hz", 1.0 / mean},
                                         {"samples", gaps.size()},
                                         {"min_gap_s", *mn},
                                         {"max_gap_s", *mx},
                                         {"std_dev_gap_s", sd}}
                              .dump()
                              .c_str());
    } else {
      std::printf("average rate: %.3f Hz  min %.2f ms  max %.2f ms  std dev %.2f ms  n=%zu\n",
                  1.0 / mean, *mn * 1e3, *mx * 1e3, sd * 1e3, gaps.size());
    }
    std::fflush(stdout);
    any_window = true;
  };
  while (!stop) {
    for (const auto& s : reader.take()) {
      if (!s.valid) continue;
      const auto now = steady_clock::now();
      if (last) gaps.push_back(duration<double>(now - *last).count());
      last = now;
      ++total;
    }
    const auto now = steady_clock::now();
    if (now - window_start >= to_ns(window_s)) {
      report();
      gaps.clear();
      window_start = now;
    }
    if (now >= end) break;
    (void)reader.wait_for_data(std::min<nanoseconds>(
        {end - now, window_start + to_ns(window_s) - now, milliseconds(100)}));
  }
  (void)any_window;
  return total > 0 ? exit_code::kOk : exit_code::kFailure;
}

int component_list(const DdsOptions& o, const std::vector<std::string>& wait_for) {
  const rt::SignalWatcher signals{nullptr};
  const rt::Participant participant = make_participant(o);
  rt::HeartbeatMonitor monitor(participant);
  // Heartbeats are transient-local: everything alive arrives right after matching. Wait the window,
  // or less when the caller named the components it expects.
  (void)monitor.wait_until(
      [&](const std::vector<rt::PeerStatus>& peers) {
        if (wait_for.empty()) return false;
        return std::all_of(wait_for.begin(), wait_for.end(), [&](const std::string& n) {
          return std::any_of(peers.begin(), peers.end(), [&](const rt::PeerStatus& p) {
            return p.name == n && p.liveness == rt::Liveness::kAlive;
          });
        });
      },
      to_ns(o.timeout_s));
  const auto peers = monitor.snapshot();
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& p : peers) {
      j.push_back({{"name", p.name},
                   {"state", std::string(rt::to_string(p.state))},
                   {"alive", std::string(rt::to_string(p.liveness))},
                   {"rate_hz", p.rate_hz},
                   {"measured_rate_hz", p.measured_rate_hz},
                   {"age_s", p.age_s},
                   {"pid", p.pid},
                   {"host", p.host},
                   {"last_error", p.last_error}});
    }
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::size_t w = 4;
    for (const auto& p : peers)
      w = std::max(w, p.name.size());
    std::printf("%-*s  %-12s  %-5s  %8s  %8s  %6s  %7s  %s\n", static_cast<int>(w), "NAME", "STATE",
                "ALIVE", "RATE", "MEASURED", "AGE", "PID", "LAST ERROR");
    for (const auto& p : peers) {
      std::printf("%-*s  %-12s  %-5s  %8.2f  %8.2f  %5.1fs  %7u  %s\n", static_cast<int>(w),
                  p.name.c_str(), std::string(rt::to_string(p.state)).c_str(),
                  std::string(rt::to_string(p.liveness)).c_str(), p.rate_hz, p.measured_rate_hz,
                  p.age_s, p.pid, p.last_error.c_str());
    }
    if (peers.empty())
      std::fprintf(stderr, "component list: no heartbeats seen in %.1f s\n", o.timeout_s);
  }
  for (const auto& n : wait_for) {
    const bool ok = std::any_of(peers.begin(), peers.end(), [&](const rt::PeerStatus& p) {
      return p.name == n && p.liveness == rt::Liveness::kAlive;
    });
    if (!ok) {
      std::fprintf(stderr, "component list: '%s' is not alive\n", n.c_str());
      return exit_code::kFailure;
    }
  }
  return exit_code::kOk;
}

}  // namespace

void add_runtime_commands(CLI::App& app, Context& context) {
  auto* topic = app.add_subcommand("topic", "Inspect DDS topics (built-in discovery topics)");
  topic->require_subcommand(1);

  {
    auto* cmd =
        topic->add_subcommand("list", "List topics with their type names, writers and readers");
    auto o = std::make_shared<DdsOptions>();
    add_dds_options(*cmd, *o, 1.5, "Seconds to collect discovery data");
    cmd->callback([o, &context] { topic_list(*o, context.verbose()); });
  }
  {
    auto* cmd = topic->add_subcommand(
        "info", "Show a topic's type and every writer and reader with its QoS");
    auto o = std::make_shared<DdsOptions>();
    auto name = std::make_shared<std::string>();
    cmd->add_option("topic", *name, "Topic name")->required();
    add_dds_options(*cmd, *o, 1.5, "Seconds to collect discovery data");
    cmd->callback([=, &context] { context.exit_code = topic_info(*name, *o); });
  }
  {
    auto* cmd = topic->add_subcommand(
        "echo", "Print samples of a topic (JSON for known types, CDR hex otherwise)");
    auto o = std::make_shared<DdsOptions>();
    auto name = std::make_shared<std::string>();
    auto count = std::make_shared<long>(0);
    auto duration = std::make_shared<double>(0);
    auto raw = std::make_shared<bool>(false);
    cmd->add_option("topic", *name, "Topic name")->required();
    add_dds_options(*cmd, *o, 5, "Seconds to wait for a writer of the topic");
    cmd->add_option("-n,--count", *count, "Exit after this many samples (0 = until Ctrl-C)");
    cmd->add_option("--duration", *duration, "Stop after this many seconds (0 = no limit)");
    cmd->add_flag("--raw", *raw, "Print the serialized CDR (size + hex) even for known types");
    cmd->callback([=, &context] {
      context.exit_code = topic_echo(*name, *o, *count, *duration, *raw, context.quiet());
    });
  }
  {
    auto* cmd = topic->add_subcommand(
        "pub", "Publish a sample given as JSON (the fields `topic echo` prints) on a topic");
    auto o = std::make_shared<DdsOptions>();
    auto p = std::make_shared<PubOptions>();
    auto name = std::make_shared<std::string>();
    auto text = std::make_shared<std::string>();
    cmd->add_option("topic", *name, "Topic name")->required();
    cmd->add_option("json", *text, "The sample as a JSON object (every field, as echo prints it)")
        ->required();
    cmd->add_option("--domain", o->domain, "DDS domain id (default: $ETHOARENA_DOMAIN, else 0)");
    cmd->add_option("--type", p->type,
                    "DDS type name (needed only for a topic that is not ethoarena's)");
    cmd->add_option("-r,--rate", p->rate_hz, "Samples per second with --times > 1")
        ->capture_default_str();
    cmd->add_option("-t,--times", p->times, "Samples to publish (0 = until Ctrl-C)")
        ->capture_default_str();
    cmd->add_option("--wait-matched", p->wait_matched_s,
                    "Seconds to wait for a reader before the first sample")
        ->capture_default_str();
    cmd->add_option("--linger", p->linger_s,
                    "Seconds to wait for the readers' acknowledgements before leaving")
        ->capture_default_str();
    cmd->footer(
        "Exit codes: 0 published, 2 usage (unknown topic or type, bad option), 65 a sample that "
        "is no JSON or does not fit the type (the message names the field).");
    cmd->callback(
        [=, &context] { context.exit_code = topic_pub(*name, *text, *p, *o, context.quiet()); });
  }
  {
    auto* cmd = topic->add_subcommand("hz", "Measure the publishing rate of a topic");
    auto o = std::make_shared<DdsOptions>();
    auto name = std::make_shared<std::string>();
    auto window = std::make_shared<double>(1.0);
    auto duration = std::make_shared<double>(0);
    cmd->add_option("topic", *name, "Topic name")->required();
    add_dds_options(*cmd, *o, 5, "Seconds to wait for a writer of the topic");
    cmd->add_option("--window", *window, "Seconds per report")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--duration", *duration, "Stop after this many seconds (0 = until Ctrl-C)");
    cmd->callback([=, &context] { context.exit_code = topic_hz(*name, *o, *window, *duration); });
  }

  auto* component =
      app.add_subcommand("component", "Inspect running ethoarena components (heartbeats)");
  component->require_subcommand(1);
  {
    auto* cmd = component->add_subcommand(
        "list", "List components: name, state, rate, liveness, last error");
    auto o = std::make_shared<DdsOptions>();
    auto wait_for = std::make_shared<std::vector<std::string>>();
    add_dds_options(*cmd, *o, 1.5, "Seconds to collect heartbeats");
    cmd->add_option(
        "--wait-for", *wait_for,
        "Return as soon as these components are alive; exit 1 if one is not (repeatable)");
    cmd->callback([=, &context] { context.exit_code = component_list(*o, *wait_for); });
  }
}

}  // namespace ethoarena::cli
