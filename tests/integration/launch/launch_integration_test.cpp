// `ethoarena launch` with the ping/pong demo: real processes, loopback config, domains 150–159
// and 230–232.
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <fstream>

#include "ethoarena/launch/launch_file.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/testing/process.hpp"

namespace ethoarena::launch {
namespace {
using namespace std::chrono_literals;
using testing::Bin;
using testing::Process;
using testing::TempDir;

class Launch : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& body) {
    const auto path = dir_.path() / name;
    std::ofstream(path) << body;
    return path.string();
  }
  std::string Header(int domain) const {
    return "domain: " + std::to_string(domain) + "\ndds_config: " + ETHOARENA_SOURCE_DIR +
           "/deploy/cyclonedds/loopback.xml\ngrace_period: 3\n";
  }
  std::unique_ptr<Process> Run(const std::string& file, const std::string& label) {
    return std::make_unique<Process>(std::vector<std::string>{Bin("ethoarena"), "launch", file},
                                     std::map<std::string, std::string>{}, dir_.path(), label);
  }
  static runtime::Participant Observer(int domain) {
    return runtime::Participant(
        runtime::DomainOptions{.domain_id = domain, .config = testing::LoopbackUri()});
  }
  static std::optional<runtime::PeerStatus> AlivePeer(runtime::HeartbeatMonitor& m,
                                                      const std::string& name,
                                                      std::chrono::seconds timeout) {
    std::optional<runtime::PeerStatus> found;
    (void)m.wait_until(
        [&](const auto& peers) {
          for (const auto& p : peers) {
            if (p.name == name && p.liveness == runtime::Liveness::kAlive) found = p;
          }
          return found.has_value();
        },
        timeout);
    return found;
  }
  TempDir dir_;
};

TEST_F(Launch, DemoRunsToCompletionAndStopsEverything) {
  const auto file = Write("demo.yaml", Header(150) + R"(components:
  - name: pong
    binary: ethoarena-pong
  - name: ping
    binary: ethoarena-ping
    args: [--rate, "50"]
    params: {count: 20}
    wait: true
)");
  auto launch = Run(file, "launch");
  const auto st = launch->wait(60s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 0) << launch->err();
  EXPECT_NE(launch->out().find("ping: 20 samples"), std::string::npos) << launch->out();
  EXPECT_NE(launch->err().find("launch: 'pong' stopped (exited with code 0)"), std::string::npos)
      << launch->err();
}

// `ethoarena launch f.yaml | head -1`: the reader goes away, the launcher is not killed by SIGPIPE
// and still supervises its run to the end (exit 0, not 141).
TEST_F(Launch, AClosedOutputPipeDoesNotKillTheLauncher) {
  const auto file = Write("pipe.yaml", Header(155) + R"(components:
  - name: pong
    binary: ethoarena-pong
  - name: ping
    binary: ethoarena-ping
    args: [--rate, "50"]
    params: {count: 40}
    wait: true
)");
  const std::string script = "set -o pipefail; '" + testing::Bin("ethoarena") + "' launch '" +
                             file + "' 2>&1 | head -c 1 >/dev/null; exit ${PIPESTATUS[0]}";
  Process shell({"/bin/bash", "-c", script}, {}, dir_.path(), "pipe");
  const auto st = shell.wait(60s);
  ASSERT_TRUE(st);
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 0) << shell.err();
}

// A launcher killed with SIGKILL (no chance to stop anything) orphans nothing: its components get
// SIGTERM from the kernel (PR_SET_PDEATHSIG) and stop.
TEST_F(Launch, ComponentsDieWithAKilledLauncher) {
  constexpr int kDomain = 156;
  const auto file = Write("orphans.yaml", Header(kDomain) + R"(components:
  - name: pong
    binary: ethoarena-pong
)");
  const auto observer = Observer(kDomain);
  runtime::HeartbeatMonitor monitor(observer);
  auto launch = Run(file, "launch");
  const auto pong = AlivePeer(monitor, "pong", 20s);
  ASSERT_TRUE(pong);
  const pid_t pid = static_cast<pid_t>(pong->pid);
  // A pidfd becomes readable when the process ends (also for a process that is not our child).
  const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
  ASSERT_GE(pidfd, 0) << "pidfd_open(" << pid << ")";
  launch->kill_hard();
  pollfd ready{.fd = pidfd, .events = POLLIN, .revents = 0};
  const int n = ::poll(&ready, 1, 10000);
  ::close(pidfd);
  EXPECT_EQ(n, 1) << "pong (pid " << pid << ") outlived its launcher by 10 s";
}

// -q and -v reach the launcher and, through $ETHOARENA_VERBOSITY, every component it starts:
// quiet prints no launcher event and no parameter dump (only the result on stdout), the default
// prints events but no parameters, -v prints each component's parameters.
TEST_F(Launch, QuietAndVerboseReachTheLauncherAndEveryComponent) {
  const auto file = Write("verbosity.yaml", Header(230) + R"(components:
  - name: pong
    binary: ethoarena-pong
  - name: ping
    binary: ethoarena-ping
    args: [--rate, "50"]
    params: {count: 10}
    wait: true
)");
  const auto run = [&](const std::vector<std::string>& flags, const std::string& label) {
    std::vector<std::string> args{Bin("ethoarena")};
    args.insert(args.end(), flags.begin(), flags.end());
    args.insert(args.end(), {"launch", file});
    Process p(args, {}, dir_.path(), label);
    const auto st = p.wait(60s);
    EXPECT_TRUE(st && st->exited && st->code == 0) << p.err();
    return std::pair{p.out(), p.err()};
  };
  const auto [quiet_out, quiet_err] = run({"-q"}, "quiet");
  EXPECT_NE(quiet_out.find("ping: 10 samples"), std::string::npos) << quiet_out;
  EXPECT_EQ(quiet_err.find("launch:"), std::string::npos) << quiet_err;
  EXPECT_EQ(quiet_err.find("parameters:"), std::string::npos) << quiet_err;
  const auto [normal_out, normal_err] = run({}, "normal");
  EXPECT_NE(normal_err.find("launch: started 'pong'"), std::string::npos) << normal_err;
  EXPECT_EQ(normal_err.find("parameters:"), std::string::npos) << normal_err;
  const auto [verbose_out, verbose_err] = run({"-v"}, "verbose");
  EXPECT_NE(verbose_err.find("[pong] parameters:"), std::string::npos) << verbose_err;
  EXPECT_NE(verbose_err.find("[ping] parameters:"), std::string::npos) << verbose_err;
  // Quiet keeps the errors: the component's own line and the launcher's verdict.
  const auto failing = Write("failing.yaml", Header(230) + R"(components:
  - name: lonely
    binary: ethoarena-ping
    args: [--rate, "-1"]
)");
  Process p({Bin("ethoarena"), "-q", "launch", failing}, {}, dir_.path(), "quiet_failure");
  const auto st = p.wait(60s);
  ASSERT_TRUE(st && st->exited);
  EXPECT_EQ(st->code, 1);
  EXPECT_NE(p.err().find("--rate must not be negative"), std::string::npos) << p.err();
  EXPECT_NE(p.err().find("launch: FAILED: component 'lonely' exited with code 2"),
            std::string::npos)
      << p.err();
  EXPECT_EQ(p.err().find("launch: started"), std::string::npos) << p.err();
}

TEST_F(Launch, FailedComponentIsReportedByNameWithNonZeroExit) {
  // No pong: ping collects nothing and exits 1 after its run time.
  const auto file = Write("fail.yaml", Header(151) + R"(components:
  - name: lonely
    binary: ethoarena-ping
    args: [--run-for, "1"]
    params: {count: 5}
)");
  auto launch = Run(file, "launch");
  const auto st = launch->wait(60s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 1) << launch->err();
  EXPECT_NE(launch->err().find("launch: FAILED: component 'lonely' exited with code 1"),
            std::string::npos)
      << launch->err();
}

TEST_F(Launch, KilledComponentFailsTheLaunchAndTheOthersAreStopped) {
  constexpr int kDomain = 152;
  const auto file = Write("kill.yaml", Header(kDomain) + R"(components:
  - name: pong
    binary: ethoarena-pong
  - name: ping
    binary: ethoarena-ping
    params: {count: 0}
)");
  const auto observer = Observer(kDomain);
  runtime::HeartbeatMonitor monitor(observer);
  auto launch = Run(file, "launch");
  const auto pong = AlivePeer(monitor, "pong", 20s);
  ASSERT_TRUE(pong);
  ASSERT_TRUE(AlivePeer(monitor, "ping", 20s));
  ::kill(static_cast<pid_t>(pong->pid), SIGKILL);
  const auto st = launch->wait(30s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 1) << launch->err();
  const auto err = launch->err();
  EXPECT_NE(err.find("FAILED: component 'pong' killed by signal 9"), std::string::npos) << err;
  EXPECT_NE(err.find("launch: 'ping' stopped"), std::string::npos) << err;
}

TEST_F(Launch, NotRequiredComponentFailsAloneAndTheLaunchStillExitsOne) {
  // `lonely` fails at once (a negative rate is a usage error); the others are not stopped: ping
  // runs its two seconds against pong and ends the launch.
  const auto file = Write("optional.yaml", Header(154) + R"(components:
  - name: lonely
    binary: ethoarena-ping
    args: [--rate, "-1"]
    required: false
  - name: pong
    binary: ethoarena-pong
  - name: ping
    binary: ethoarena-ping
    args: [--run-for, "2"]
    params: {count: 0}
    wait: true
)");
  auto launch = Run(file, "launch");
  const auto st = launch->wait(60s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 1) << launch->err();
  const auto err = launch->err();
  EXPECT_NE(err.find("launch: 'lonely' failed but is not required: continuing"), std::string::npos)
      << err;
  EXPECT_NE(err.find("launch: 'ping' exited with code 0"), std::string::npos) << err;
  EXPECT_NE(err.find("launch: done"), std::string::npos) << err;
  EXPECT_NE(err.find("launch: FAILED: component 'lonely' exited with code 2"), std::string::npos)
      << err;
  EXPECT_LT(err.find("continuing"), err.find("'ping' exited"));
}

TEST_F(Launch, RestartPolicyRestartsAndSigtermStopsAllCleanly) {
  constexpr int kDomain = 153;
  const auto file = Write("restart.yaml", Header(kDomain) + R"(components:
  - name: pong
    binary: ethoarena-pong
    restart: on-failure
    max_restarts: 2
)");
  const auto observer = Observer(kDomain);
  runtime::HeartbeatMonitor monitor(observer);
  auto launch = Run(file, "launch");
  const auto first = AlivePeer(monitor, "pong", 20s);
  ASSERT_TRUE(first);
  ::kill(static_cast<pid_t>(first->pid), SIGKILL);
  std::optional<runtime::PeerStatus> second;
  ASSERT_TRUE(monitor.wait_until(
      [&](const auto& peers) {
        for (const auto& p : peers) {
          if (p.name == "pong" && p.pid != first->pid && p.liveness == runtime::Liveness::kAlive)
            second = p;
        }
        return second.has_value();
      },
      20s));
  launch->signal(SIGTERM);
  const auto st = launch->wait(30s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 0) << launch->err();
  EXPECT_NE(launch->err().find("launch: restarted 'pong' (1/2)"), std::string::npos)
      << launch->err();
  EXPECT_NE(launch->err().find("launch: 'pong' stopped (exited with code 0)"), std::string::npos)
      << launch->err();
}

TEST_F(Launch, UnknownBinaryIsAnErrorWithFileAndLine) {
  const auto file =
      Write("nobin.yaml", "components:\n  - name: x\n    binary: ethoarena-does-not-exist\n");
  auto launch = Run(file, "launch");
  const auto st = launch->wait(20s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 65);
  EXPECT_NE(
      launch->err().find(
          file +
          ":3:13: validation error: component 'x': binary 'ethoarena-does-not-exist' not found"),
      std::string::npos)
      << launch->err();
  // … and what was expected: the components that are there.
  EXPECT_NE(launch->err().find("components there: "), std::string::npos) << launch->err();
  EXPECT_NE(launch->err().find("ethoarena-pong"), std::string::npos) << launch->err();
}

TEST_F(Launch, UnknownParameterIsAnErrorWithFileAndLine) {
  const auto file = Write("param.yaml",
                          "components:\n  - name: p\n    binary: ethoarena-ping\n    params:\n"
                          "      count: 3\n      speed: 9\n");
  auto launch = Run(file, "launch");
  const auto st = launch->wait(20s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 65);
  EXPECT_NE(
      launch->err().find(file + ":6:7: validation error: component 'p' has no parameter 'speed'"),
      std::string::npos)
      << launch->err();
  EXPECT_NE(launch->err().find("(known: "), std::string::npos) << launch->err();
  EXPECT_NE(launch->err().find("count"), std::string::npos) << launch->err();  // ping declares it
}

TEST_F(Launch, UnknownKeyIsAnErrorNamingTheAllowedOnes) {
  const auto file =
      Write("key.yaml", "components:\n  - name: p\n    binary: ethoarena-ping\n    colour: red\n");
  auto launch = Run(file, "launch");
  const auto st = launch->wait(20s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 65);
  EXPECT_NE(launch->err().find(file + ":4:5: validation error: unknown key 'colour' in a component "
                                      "(allowed: args, "),
            std::string::npos)
      << launch->err();
}

TEST(LaunchFile, ParsesEveryField) {
  const std::string text = R"(domain: 7
grace_period: 1.5
startup_timeout: 4
components:
  - name: pong
    namespace: lab
    binary: ethoarena-pong
    restart: always
    max_restarts: 5
  - name: ping
    binary: ethoarena-ping
    args: [--rate, "10"]
    params:
      count: 3
      back_to_back: true
    wait: true
)";
  const auto spec =
      parse_launch_text(text, "t.yaml", ParseOptions{.search_path = {ETHOARENA_BIN_DIR}});
  EXPECT_EQ(spec.domain, 7);
  EXPECT_DOUBLE_EQ(spec.grace_period_s, 1.5);
  ASSERT_EQ(spec.components.size(), 2u);
  EXPECT_EQ(spec.components[0].qualified_name(), "lab/pong");
  EXPECT_EQ(spec.components[0].restart, RestartPolicy::kAlways);
  EXPECT_EQ(spec.components[0].max_restarts, 5);
  EXPECT_EQ(spec.components[1].args, (std::vector<std::string>{"--rate", "10"}));
  ASSERT_EQ(spec.components[1].params.size(), 2u);
  EXPECT_TRUE(spec.components[1].wait);
}

TEST(LaunchFile, AcceptsTheSstSchemaSpellingsAndVariables) {
  // deploy/launch/sst.yaml spells binary `executable`, names the component that ends the run
  // `main`, sets `clock:` and `required:` and uses ${…} variables.
  const std::string text = R"(launch: demo
main: ping
components:
  - name: pong
    executable: ethoarena-pong
    clock: ${clock}
    required: false
  - name: ping
    executable: ethoarena-ping
    params: {count: "${n}"}
)";
  ParseOptions o{.search_path = {ETHOARENA_BIN_DIR}};
  o.variables = {{"clock", "lockstep"}, {"n", "7"}};
  const auto spec = parse_launch_text(text, "t.yaml", o);
  EXPECT_EQ(spec.name, "demo");
  ASSERT_EQ(spec.components.size(), 2u);
  EXPECT_EQ(spec.components[0].args, (std::vector<std::string>{"--clock", "lockstep"}));
  EXPECT_FALSE(spec.components[0].required);
  EXPECT_TRUE(spec.components[1].wait);
  EXPECT_EQ(spec.components[1].params.at(0).value, "7");
  o.variables.erase("n");
  try {
    (void)parse_launch_text(text, "t.yaml", o);
    ADD_FAILURE() << "unset variable accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:10:21"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--set n=VALUE"), std::string::npos) << e.what();
  }
}

TEST(LaunchFile, RejectsUnknownKeysAndBadValuesWithLocation) {
  const ParseOptions o{.search_path = {ETHOARENA_BIN_DIR}, .check_parameters = false};
  auto expect_error = [&](const std::string& text, const std::string& where) {
    try {
      (void)parse_launch_text(text, "t.yaml", o);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  };
  expect_error("components:\n  - name: a\n    binary: ethoarena-pong\n    colour: red\n",
               "t.yaml:4:5");
  expect_error("domians: 3\ncomponents: []\n", "t.yaml:1:1");
  expect_error("components:\n  - name: a\n    binary: ethoarena-pong\n    restart: sometimes\n",
               "t.yaml:4:14");
  expect_error(
      "components:\n  - name: a\n    binary: ethoarena-pong\n  - name: a\n    binary: "
      "ethoarena-pong\n",
      "used twice");
  expect_error("components: [\n", "t.yaml:");
  expect_error("domain: 999\ncomponents:\n  - {name: a, binary: ethoarena-pong}\n", "t.yaml:1:9");
  // A path the kernel refuses (ENAMETOOLONG) is an error at its line, not an escaping exception.
  expect_error("dds_config: " + std::string(5000, 'S') +
                   "\ncomponents:\n  - {name: a, binary: " + std::string(5000, 'b') + "}\n",
               "t.yaml:1:13");
}

}  // namespace
}  // namespace ethoarena::launch
