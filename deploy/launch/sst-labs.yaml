# The distributed Strange Situation Test split over three labs (docs/labs.md): the components and
# parameters of deploy/launch/sst.yaml, plus which lab runs which. Each lab runs
#   ethoarena launch deploy/launch/sst-labs.yaml --lab NAME --domain N --set … (as sst.yaml) \
#     --set arena_address=A --set brain_address=B --set devices_address=C --set security_dir=DIR
# on its own host; `--check` validates the whole deployment (and every lab's certificates).
# No `dds_config`: each lab's Cyclone configuration is generated from the labs section (unicast
# peers, no multicast, DDS Security with the lab's certificate).
launch: sst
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
    params: {seed: "${seed}", scenario: "${scenario}", model: "${model}", room: "${room}", out: "${out}"}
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
      # Over a WAN the dog brain's answer takes a round trip (40 ms in the test bed) plus its
      # decision: wait up to 90 ms of the 100 ms step for it rather than half a step (docs/labs.md).
      command_wait: "0.9"

labs:
  # The arena and the ethologist's observer: the world, its frames, the report.
  arena: {address: "${arena_address}", role: [arena, observer], components: [arena, observer]}
  # The dog's brain (the FRI automaton).
  brain: {address: "${brain_address}", role: brain, components: [dog_brain]}
  # The people and the toy (cyberdevices).
  devices: {address: "${devices_address}", role: device, components: [owner, stranger, toy]}
security: true
security_dir: "${security_dir}"
