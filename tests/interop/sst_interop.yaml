# The lock-step SST of deploy/launch/sst.yaml (without the toy device) with one more lock-step
# participant, "interop": the Fast DDS client of interop_client.cpp, which starts this file and acks
# every tick; plus the ROS 2 bridge (event driven, not in the lock-step). Used only by the interop
# test (tests/interop/CMakeLists.txt).
launch: sst_interop
dds_config: ../../deploy/cyclonedds/loopback.xml
startup_timeout: 20
components:
  - name: ros2_bridge
    executable: ethoarena-ros2-bridge
  - name: dog_brain
    executable: ethoarena-dog-brain
    clock: lockstep
    params: {seed: "1", profile: "${profile}", model: "${model}"}
  - name: owner
    executable: ethoarena-cyberdevice
    args: [--role, owner, --id, owner]
    clock: lockstep
    params: {scenario: "${scenario}"}
  - name: stranger
    executable: ethoarena-cyberdevice
    args: [--role, stranger, --id, stranger]
    clock: lockstep
    params: {scenario: "${scenario}"}
  - name: observer
    executable: ethoarena-observer
    args: [--heartbeat-period, "1"]
    clock: lockstep
    wait: true
    params: {seed: "1", scenario: "${scenario}", out: "${out}"}
  - name: arena
    executable: ethoarena-arena
    args: [--heartbeat-period, "1"]
    wait: true
    params:
      seed: "1"
      scenario: "${scenario}"
      sync: lockstep
      participants: "dog_brain,owner,stranger,observer,interop"
      frame_rate: "1"
      frame_width: "320"
      frame_height: "240"
