# The Strange Situation Test in the Intelligent Space (dissertation 5.6), with the simulated positioning
# system and the simulated MOGI robot speaking the real protocols:
#
#   robot_sim --pty--> robot_bridge <--DDS-- dog_brain          (dog commands)
#   robot_sim --DDS truth--> vision_sim --UDP--> vision_adapter --DDS observed poses--> robot_bridge
#
# Same launch schema as sst.yaml; ${…} are filled in by the launcher (seed, scenario, profile, model, out,
# clock, sync); the robot's pty is linked as ${out}/robot.pty while the run lasts. The SST runs in
# real time (a robot cannot run in lock-step). The vision adapter publishes on its own observed-pose
# topic, not on ethoarena/sst/pose, until the arena has an Intelligent Space mode that follows observed
# poses for tracked bodies (docs/ispace.md, "What is missing"); the robot therefore mirrors the simulated
# dog's commands while the arena still simulates the dog's body, and the observer's findings are those of
# the distributed SST.
launch: ispace
dds_config: ../cyclonedds/loopback.xml
main: arena
components:
  - name: dog_brain
    executable: ethoarena-dog-brain
    clock: realtime
    params: {seed: "${seed}", profile: "${profile}", model: "${model}"}
  - name: owner
    executable: ethoarena-cyberdevice
    args: [--role, owner, --id, owner]
    clock: realtime
    params: {scenario: "${scenario}"}
  - name: stranger
    executable: ethoarena-cyberdevice
    args: [--role, stranger, --id, stranger]
    clock: realtime
    params: {scenario: "${scenario}"}
  - name: toy
    executable: ethoarena-cyberdevice
    args: [--role, toy, --id, toy]
  - name: observer
    executable: ethoarena-observer
    clock: realtime
    required: true
    params: {seed: "${seed}", scenario: "${scenario}", out: "${out}"}
  - name: robot_sim
    executable: ethoarena-robot-sim
    args: [--pty, "${out}/robot.pty"]
    params: {dog_id: dog, toy_id: robot_toy, start_x: 3.0, start_y: 2.0, failsafe_timeout: 2.0}
  - name: vision_sim
    executable: ethoarena-vision-sim
    args: [--send-to, "127.0.0.1:7600", --map, "{tags: {1: owner, 2: stranger, 3: toy, 4: robot_toy, 10: dog}, min_confidence: 0.5}"]
    params: {extra_topic: ethoarena/sst/pose, noise_m: 0.01, noise_rad: 0.02, drop_rate: 0.02,
             occlusion_rate: 0.05, occlusion_s: 0.5, seed: "${seed}"}
  - name: vision_adapter
    executable: ethoarena-vision-adapter
    args: [--listen, "127.0.0.1:7600", --map, "{tags: {1: owner, 2: stranger, 3: toy, 4: robot_toy, 10: dog}, min_confidence: 0.5}"]
    params: {pose_topic: ethoarena/ispace/observed_pose}
  - name: robot_bridge
    executable: ethoarena-robot-bridge
    args: [--serial, "${out}/robot.pty", --baud, "115200"]
    required: true
    params: {pose_topic: ethoarena/ispace/observed_pose, toy_id: robot_toy, command_timeout: 0.5}
  - name: arena
    executable: ethoarena-arena
    required: true
    params:
      seed: "${seed}"
      scenario: "${scenario}"
      sync: realtime
      frame_rate: 0
