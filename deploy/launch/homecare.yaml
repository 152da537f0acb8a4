# The home-care monitoring system, distributed (docs/homecare.md, "Distributed"):
# `ethoarena homecare run --distributed` starts these components with the launcher of
# `ethoarena launch` (docs/launch.md) on a private DDS domain and fills in ${…}. By hand:
#   ethoarena launch deploy/launch/homecare.yaml --domain 42 --set out=/tmp/hc --set duration=600
# Lock-step: the monitor is the clock master; every other DDS part answers each tick. With speed > 0
# (`--realtime --speed X`) the monitor paces the ticks by the wall clock, X simulated seconds a second. The UDP
# links (beacons → adapter, bridge ↔ robot) carry the wire formats of idl/wire/ultrasonic.proto
# and idl/wire/pioneer.proto. `ethoarena launch deploy/launch/homecare.yaml --show-args` lists
# the arguments; each has a default, so `--check` works without any --set.
launch: homecare
args:
  seed: {default: "1", description: "random seed (as ethoarena homecare run --seed)"}
  days: {default: "1", description: "simulated days"}
  duration: {default: "0", description: "simulated seconds (0: the whole days)"}
  timeline_day: {default: "1", description: "the day of timeline.csv and dayN.svg"}
  scene: {default: "", description: "scene file (empty: scenes/homecare/apartment.home)"}
  model: {default: "", description: "robot model file (empty: scenes/homecare/robot.model)"}
  incidents: {default: "", description: "extra incidents, comma-separated KIND@DAY:HH:MM[:SS][/ZONE]"}
  scripted: {default: "true", description: "add the scripted plan (one incident a day)"}
  fail_beacons: {default: "", description: "silent beacon ids, comma-separated"}
  outliers: {default: "-1", description: "share of multipath outliers (-1: the default 0.05)"}
  out: {default: "", description: "report directory the monitor writes (empty: none)"}
  force: {default: "false", description: "replace a non-empty directory that is no earlier report"}
  ultrasonic_port: {default: "7610", description: "UDP port of the ultrasonic adapter on 127.0.0.1"}
  robot_port: {default: "7620", description: "UDP port of the robot (pioneer_sim) on 127.0.0.1"}
  speed: {default: "0", description: "real time: simulated seconds per wall second (0: lock-step as fast as possible)"}
  console: {default: "127.0.0.1:8080", description: "HOST:PORT of the operator console (homecare run leaves it out without --console)"}
  console_tokens: {default: "", description: "the console's token file (empty: none; required off loopback)"}
dds_config: ../cyclonedds/loopback.xml
startup_timeout: 20
components:
  # The robot: a UDP peer of the bridge, not a DDS lock-step part; answers every command at once.
  - name: pioneer_sim
    executable: ethoarena-pioneer-sim
    params: {scene: "${scene}", lockstep: "true", listen: "127.0.0.1:${robot_port}", allow: "127.0.0.1/32"}
  - name: pioneer_bridge
    executable: ethoarena-pioneer-bridge
    clock: lockstep
    args: [--param, "robot=127.0.0.1:${robot_port}"]
    params: &run {seed: "${seed}", days: "${days}", duration: "${duration}", scene: "${scene}",
                  model: "${model}", incidents: "${incidents}", scripted: "${scripted}",
                  fail_beacons: "${fail_beacons}", outliers: "${outliers}",
                  timeline_day: "${timeline_day}"}
  - name: ultrasonic_adapter
    executable: ethoarena-ultrasonic-adapter
    clock: lockstep
    args: [--param, "listen=127.0.0.1:${ultrasonic_port}", --param, "allow=127.0.0.1/32"]
    params: *run
  - name: ultrasonic_sim
    executable: ethoarena-ultrasonic-sim
    clock: lockstep
    args: [--param, "to=127.0.0.1:${ultrasonic_port}"]
    params: *run
  - name: resident
    executable: ethoarena-homecare-resident
    clock: lockstep
    params: *run
  - name: caregiver
    executable: ethoarena-homecare-caregiver
    clock: lockstep
    params: *run
  - name: brain
    executable: ethoarena-homecare-brain
    clock: lockstep
    params: *run
  # Optional: the operator console with its home-care scene (docs/console.md, "Scenes"): the
  # apartment, resident, robot and alerts live, and buttons that trigger incidents.
  # `ethoarena homecare run --distributed --realtime --console HOST:PORT` keeps it; without
  # --console it is left out. It is no lock-step part.
  - name: console
    executable: ethoarena-console
    required: false
    params: {listen: "${console}", tokens: "${console_tokens}", scene: homecare, homecare_scene: "${scene}"}
  # The run is done when the monitor (last tick, report written) has exited; the others are then
  # stopped.
  - name: monitor
    executable: ethoarena-homecare-monitor
    wait: true
    args: [--param, "out=${out}", --param, "force=${force}", --param, "speed=${speed}"]
    params: *run
