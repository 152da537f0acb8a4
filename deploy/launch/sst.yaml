# The standard Strange Situation Test, distributed: `ethoarena sst run` (without --inprocess) and
# deploy/run.sh start these components with the launcher of `ethoarena launch` (docs/launch.md) on a
# private DDS domain. ${…} are filled in by `ethoarena sst run`: seed, scenario, profile, model, room, out,
# frames_out, frame_rate, clock (lockstep|realtime), sync (the same, for the arena). By hand:
#   ethoarena launch deploy/launch/sst.yaml --domain 42 --set seed=1 --set clock=lockstep …
# In lock-step mode the arena is the clock master; the others answer every tick.
# deploy/docker-compose.yml runs the same components as containers (a test keeps the two in step).
launch: sst
dds_config: ../cyclonedds/loopback.xml
startup_timeout: 20            # first heartbeat; generous for a loaded machine
components:
  # A dead dog brain or cyberdevice is reported and the run goes on without it (the arena stops the
  # dog, a person carries on with their last action); the exit code is then 1.
  - name: dog_brain
    executable: ethoarena-dog-brain
    clock: ${clock}
    required: false
    params: {seed: "${seed}", profile: "${profile}", model: "${model}", room: "${room}"}
  - name: owner
    executable: ethoarena-cyberdevice
    args: [--role, owner, --id, owner]
    clock: ${clock}
    required: false
    params: {scenario: "${scenario}", room: "${room}"}
  - name: stranger
    executable: ethoarena-cyberdevice
    args: [--role, stranger, --id, stranger]
    clock: ${clock}
    required: false
    params: {scenario: "${scenario}", room: "${room}"}
  - name: toy
    executable: ethoarena-cyberdevice
    args: [--role, toy, --id, toy]
    required: false
  # The run is done when the arena (last tick) and the observer (report written) have exited; the
  # others are then stopped. Every component heartbeats once a second (the runtime's default, from
  # its own thread, also while it waits for a peer): one that pauses is waited for, one silent for
  # five periods (5 s) is hung and killed (docs/safety.md).
  - name: observer
    executable: ethoarena-observer
    clock: ${clock}
    wait: true
    params: {seed: "${seed}", scenario: "${scenario}", room: "${room}", out: "${out}"}
  - name: arena
    executable: ethoarena-arena
    wait: true
    params:
      seed: "${seed}"
      scenario: "${scenario}"
      room: "${room}"
      sync: "${sync}"
      frames_out: "${frames_out}"
      frame_rate: "${frame_rate}"
