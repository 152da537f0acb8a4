# The Strange Situation Test in the Intelligent Space (dissertation 5.6): the dog's body is a robot,
# seen by cameras in the room. Here both devices are simulators speaking the real protocols:
#
#   dog_brain --DDS dog command--> robot_bridge --serial (pty)--> robot_sim       the robot drives
#   robot_sim --DDS truth--> vision_sim --UDP--> vision_adapter --DDS observed poses--> arena, bridge
#   arena --DDS ethoarena/sst/world, ethoarena/sst/pose--> dog_brain, observer    one world for all
#
# The arena runs in its Intelligent Space mode (`tracked: dog`): the dog's body follows the robot as
# the cameras see it, so the dog brain drives a real body and perceives where it really went. The
# owner, the stranger and the toy are simulated by the arena as usual; the vision simulator films
# them too (from ethoarena/sst/pose), which gives the bridge the toy to fetch, but the arena does not
# follow its own bodies back. With real people, list them in `tracked` (and the toy once it wears a
# tag) and replace the simulators by the real positioning system and robot.
#
# Run it with `ethoarena launch` (`out` is required: the report directory; the robot's pty is linked
# next to it as ${out}.robot.pty while the run lasts; `--show-args` lists the rest and their defaults):
#   ethoarena launch deploy/launch/ispace.yaml --set out=DIR --set scenario=scenes/sst/short.scenario
# The positioning system sends to UDP ${vision_address}:${vision_port} (7600 by default): a real lab sets
# the port its cameras send to, and its calibration file (docs/ispace.md, "Calibration").
# Everything runs in real time (a robot cannot wait for lock-step ticks); the standard scenario takes
# 14 minutes, scenes/sst/short.scenario 70 s. The launch is done when the observer wrote its report.
launch: ispace
args:
  out: {description: "report directory the observer writes (required)"}
  seed: {default: "1", description: "random seed"}
  scenario: {default: "", description: "scenario file (empty: scenes/sst/standard.scenario)"}
  profile: {default: "", description: "dog profile (empty: scenes/sst/profiles/typical.profile)"}
  model: {default: "", description: "dog model file (empty: scenes/sst/dog.model)"}
  vision_address: {default: "127.0.0.1", description: "address the vision adapter listens on (and the simulator sends to)"}
  vision_port: {default: "7600", description: "UDP port of the positioning system's datagrams"}
  vision_allow: {default: "127.0.0.1/32", description: "senders the vision adapter accepts (IPv4 CIDR)"}
  calibration: {default: "", description: "positioning-system frame -> room frame file (empty: identity)"}
dds_config: ../cyclonedds/loopback.xml
main: observer
components:
  - name: dog_brain
    executable: ethoarena-dog-brain
    required: false
    clock: realtime
    params: {seed: "${seed}", profile: "${profile}", model: "${model}"}
  - name: owner
    executable: ethoarena-cyberdevice
    required: false
    args: [--role, owner, --id, owner]
    clock: realtime
    params: {scenario: "${scenario}"}
  - name: stranger
    executable: ethoarena-cyberdevice
    required: false
    args: [--role, stranger, --id, stranger]
    clock: realtime
    params: {scenario: "${scenario}"}
  - name: toy
    executable: ethoarena-cyberdevice
    required: false
    args: [--role, toy, --id, toy]
  - name: observer
    executable: ethoarena-observer
    clock: realtime
    required: true
    params: {seed: "${seed}", scenario: "${scenario}", out: "${out}"}
  # The robot starts where the simulated dog would (sst::Room::dog_start, facing -y), with its own toy
  # where the arena's lies; as fast as the simulated dog (1.8 m/s), as the robot's own limits allow.
  - name: robot_sim
    executable: ethoarena-robot-sim
    args: [--pty, "${out}.robot.pty"]
    params: {dog_id: dog, toy_id: robot_toy, start_x: 2.4, start_y: 2.6, start_heading: -1.5708,
             toy_x: 3.0, toy_y: 2.2, max_speed: 1.8, failsafe_timeout: 2.0}
  - name: vision_sim
    executable: ethoarena-vision-sim
    args: [--send-to, "${vision_address}:${vision_port}", --map, "{tags: {1: owner, 2: stranger, 3: toy, 4: robot_toy, 10: dog}, min_confidence: 0.5}"]
    params: {extra_topic: ethoarena/sst/pose, noise_m: 0.01, noise_rad: 0.02, drop_rate: 0.02,
             occlusion_rate: 0.05, occlusion_s: 0.5, seed: "${seed}"}
  - name: vision_adapter
    executable: ethoarena-vision-adapter
    # Only the positioning system may send (here the vision simulator on this host).
    args: [--listen, "${vision_address}:${vision_port}", --allow, "${vision_allow}", --map, "{tags: {1: owner, 2: stranger, 3: toy, 4: robot_toy, 10: dog}, min_confidence: 0.5}"]
    params: {pose_topic: ethoarena/ispace/observed_pose, calibration: "${calibration}"}
  # The bridge fetches the arena's toy as the cameras see it: that is the toy the dog brain means.
  - name: robot_bridge
    executable: ethoarena-robot-bridge
    args: [--serial, "${out}.robot.pty", --baud, "115200"]
    required: true
    params: {pose_topic: ethoarena/ispace/observed_pose, toy_id: toy, command_timeout: 0.5,
             max_speed: 1.8, max_accel: 2.0, max_omega: 2.5}
  - name: arena
    executable: ethoarena-arena
    required: true
    params:
      seed: "${seed}"
      scenario: "${scenario}"
      sync: realtime
      frame_rate: 0
      tracked: dog
      observed_pose_topic: ethoarena/ispace/observed_pose
