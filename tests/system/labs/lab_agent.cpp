// ethoarena-lab-agent: a test participant for the labs security tests (lab_security_test.cpp).
// Joins a domain on $CYCLONEDDS_URI (a lab's configuration, secured or not) and for --seconds
// writes device poses and/or dog commands with a given id and counts what it reads, then prints
// one JSON line: {"poses": {id: n}, "commands": {id: n}, "command_writer": "ok"|"refused: …"}.
// With --read-world it also reports the world updates' steps (of the decision view, else of the
// state after): first, last, count and how many steps between first and last never arrived
// ("world": {...}). With --write-world it writes one world update per 50 ms instead, phase
// decision, whose decision view is step k (k = 1, 2, …), time 0.1·k and the dog at
// x = 1 + 0.01·k, y = 2, followed by that step's poses of the dog (the same place) and of the toy
// (0.5, 0.5), as the arena writes them (a live source for the console's tests). SIGTERM/SIGINT end
// it early (the JSON line is still printed). Exit 0; 4 when the participant cannot be created (e.g.
// an expired certificate), with the reason.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace {
using namespace ethoarena;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};  // set by SIGTERM/SIGINT (a test helper's only global)
extern "C" void on_signal(int) {
  g_stop = true;
}

template <std::size_t N>
void set(char (&field)[N], const std::string& s) {
  std::strncpy(field, s.c_str(), N - 1);
  field[N - 1] = '\0';
}
}  // namespace

int main(int argc, char** argv) {
  int domain = 0;
  double seconds = 5.0;
  std::string pose_id;
  std::string command_id;
  bool read_poses = false;
  bool read_commands = false;
  bool read_world = false;
  bool write_world = false;
  ::signal(SIGTERM, on_signal);
  ::signal(SIGINT, on_signal);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--domain")
      domain = std::stoi(next());
    else if (a == "--seconds")
      seconds = std::stod(next());
    else if (a == "--write-pose")
      pose_id = next();
    else if (a == "--write-command")
      command_id = next();
    else if (a == "--read-poses")
      read_poses = true;
    else if (a == "--read-commands")
      read_commands = true;
    else if (a == "--read-world")
      read_world = true;
    else if (a == "--write-world")
      write_world = true;
    else {
      std::fprintf(stderr, "lab-agent: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::optional<runtime::Participant> participant;
  try {
    participant.emplace(runtime::DomainOptions{.domain_id = domain});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lab-agent: no participant: %s\n", e.what());
    return 4;
  }
  nlohmann::json out{{"poses", nlohmann::json::object()}, {"commands", nlohmann::json::object()}};
  std::optional<runtime::Writer<sst_dds::DevicePose>> poses_out;
  std::optional<runtime::Writer<sst_dds::DogCommand>> commands_out;
  std::optional<runtime::Reader<sst_dds::DevicePose>> poses_in;
  std::optional<runtime::Reader<sst_dds::DogCommand>> commands_in;
  try {
    if (!pose_id.empty()) poses_out.emplace(*participant, sst_dds::topics::pose);
  } catch (const std::exception& e) {
    out["pose_writer"] = std::string("refused: ") + e.what();
  }
  if (!command_id.empty()) {
    try {
      commands_out.emplace(*participant, sst_dds::topics::dog_command);
      out["command_writer"] = "ok";
    } catch (const std::exception& e) {
      out["command_writer"] = std::string("refused: ") + e.what();
    }
  }
  if (read_poses) poses_in.emplace(*participant, sst_dds::topics::pose);
  if (read_commands) commands_in.emplace(*participant, sst_dds::topics::dog_command);
  std::optional<runtime::Reader<sst_dds::WorldUpdate>> world_in;
  if (read_world) world_in.emplace(*participant, sst_dds::topics::world);
  std::optional<runtime::Writer<sst_dds::WorldUpdate>> world_out;
  std::optional<runtime::Writer<sst_dds::DevicePose>> dog_pose_out;
  std::optional<runtime::Writer<sst_dds::DevicePose>> toy_pose_out;
  if (write_world) {
    world_out.emplace(*participant, sst_dds::topics::world);
    dog_pose_out.emplace(*participant, sst_dds::topics::pose);
    toy_pose_out.emplace(*participant, sst_dds::topics::pose);
  }
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  std::uint64_t count = 0;
  std::map<std::uint64_t, int> ticks;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  std::uint64_t k = 0;
  while (Clock::now() < end && !g_stop) {
    ++k;
    if (poses_out) {
      sst_dds::DevicePose p{};
      set(p.id, pose_id);
      p.step = k;
      poses_out->write(p);
    }
    if (commands_out) {
      sst_dds::DogCommand c{};
      set(c.id, command_id);
      c.tick = k;
      commands_out->write(c);
    }
    if (world_out) {
      sst_dds::WorldUpdate u{};
      u.phase = ethoarena_sst_PHASE_DECISION;
      u.episode = 1;
      u.has_decision = true;
      u.decision.step = k;
      u.decision.time = 0.1 * static_cast<double>(k);
      u.decision.dog.body.x = 1.0 + 0.01 * static_cast<double>(k);
      u.decision.dog.body.y = 2.0;
      world_out->write(u);
      // The step's authoritative poses, as the arena writes them after the update (toy last).
      for (const char* id : {"dog", "toy"}) {
        sst_dds::DevicePose p{};
        set(p.id, id);
        p.kind = id[0] == 'd' ? 0 : 2;
        p.x = id[0] == 'd' ? u.decision.dog.body.x : 0.5;
        p.y = id[0] == 'd' ? 2.0 : 0.5;
        p.in_room = true;
        p.step = k;
        p.time = u.decision.time;
        (id[0] == 'd' ? *dog_pose_out : *toy_pose_out).write(p);
      }
    }
    if (poses_in)
      for (const auto& s : poses_in->take(64))
        if (s.valid())
          out["poses"][std::string(sst_dds::view(s->id))] =
              out["poses"].value(std::string(sst_dds::view(s->id)), 0) + 1;
    if (commands_in)
      for (const auto& s : commands_in->take(64))
        if (s.valid())
          out["commands"][std::string(sst_dds::view(s->id))] =
              out["commands"].value(std::string(sst_dds::view(s->id)), 0) + 1;
    if (world_in)
      for (const auto& s : world_in->take(256))
        if (s.valid()) ++ticks[s->has_decision ? s->decision.step : s->after.step];
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the 20 Hz publishing pace
  }
  if (read_world && !ticks.empty()) {
    first = ticks.begin()->first;
    last = ticks.rbegin()->first;
    for (const auto& [t, n] : ticks)
      count += static_cast<std::uint64_t>(n);
    out["world"] = {{"first", first},
                    {"last", last},
                    {"count", count},
                    {"distinct", ticks.size()},
                    {"missing", last - first + 1 - ticks.size()}};
    std::vector<std::uint64_t> gaps;
    for (std::uint64_t t = first; t <= last && gaps.size() < 20; ++t)
      if (ticks.count(t) == 0) gaps.push_back(t);
    out["world"]["missing_steps"] = gaps;
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
