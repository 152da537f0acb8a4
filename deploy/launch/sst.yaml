# The standard Strange Situation Test, distributed: `ethoarena sst run` (without --inprocess) and
# deploy/run.sh start these components with the launcher of `ethoarena launch` (docs/launch.md) on a
# private DDS domain. ${…} are filled in by `ethoarena sst run`: seed, scenario, profile, model, room, out,
# frames_out, frame_rate, clock (lockstep|realtime), sync (the same, for the arena), console
# (HOST:PORT of the operator console; `sst run` leaves that component out without --console) and
# console_tokens (its token file, may be empty). By hand:
#   ethoarena launch deploy/launch/sst.yaml --domain 42 --set seed=1 --set clock=lockstep …
# In lock-step mode the arena is the clock master; the others answer every tick.
# `ethoarena launch deploy/launch/sst.yaml --show-args` lists the arguments below; each has a
# default, so `--check` works without any --set.
# deploy/docker-compose.yml runs the same components as containers (a test keeps the two in step).
launch: sst
args:
  seed: {default: "1", description: "random seed (as ethoarena sst run --seed)"}
  scenario: {default: "", description: "scenario file (empty: scenes/sst/standard.scenario)"}
  profile: {default: "", description: "dog profile (empty: scenes/sst/profiles/typical.profile)"}
  model: {default: "", description: "dog model file (empty: scenes/sst/dog.model)"}
  room: {default: "", description: "room geometry file (empty: scenes/sst/room.scene)"}
  out: {default: "", description: "report directory the observer writes (empty: publish only)"}
  frames_out: {default: "", description: "directory for the arena's PNG frames (empty: none)"}
  frame_rate: {default: "1", description: "frames per simulated second"}
  clock: {default: lockstep, description: "lockstep (as fast as possible) or realtime"}
  sync: {default: lockstep, description: "the arena's clock: the same as clock"}
  console: {default: "127.0.0.1:8080", description: "HOST:PORT of the operator console (sst run leaves it out without --console)"}
  console_tokens: {default: "", description: "the console's token file (empty: none; required off loopback)"}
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
  # Optional: the operator console (docs/console.md), a browser's view of the run and its controls.
  # `ethoarena sst run --console HOST:PORT [--console-tokens FILE]` keeps it; without --console it is
  # left out. It is not a lock-step participant; the arena obeys its clock control in real time.
  - name: console
    executable: ethoarena-console
    required: false
    params: {listen: "${console}", tokens: "${console_tokens}"}
