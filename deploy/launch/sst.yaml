# The standard Strange Situation Test, distributed: `ethoarena sst run` (without --inprocess) and
# deploy/run.sh start these components on a private DDS domain. ${…} are filled in by the launcher:
# seed, scenario, profile, model, out, frames_out, frame_rate, clock (lockstep|realtime), sync.
# In lock-step mode the arena is the clock master; the others answer every tick.
launch: sst
dds_config: ../cyclonedds/loopback.xml
main: arena
components:
  - name: dog_brain
    executable: ethoarena-dog-brain
    clock: ${clock}
    params: {seed: "${seed}", profile: "${profile}", model: "${model}"}
  - name: owner
    executable: ethoarena-cyberdevice
    args: [--role, owner, --id, owner]
    clock: ${clock}
    params: {scenario: "${scenario}"}
  - name: stranger
    executable: ethoarena-cyberdevice
    args: [--role, stranger, --id, stranger]
    clock: ${clock}
    params: {scenario: "${scenario}"}
  - name: toy
    executable: ethoarena-cyberdevice
    args: [--role, toy, --id, toy]
  - name: observer
    executable: ethoarena-observer
    clock: ${clock}
    required: true
    params: {seed: "${seed}", scenario: "${scenario}", out: "${out}"}
  - name: arena
    executable: ethoarena-arena
    required: true
    params:
      seed: "${seed}"
      scenario: "${scenario}"
      sync: "${sync}"
      frames_out: "${frames_out}"
      frame_rate: "${frame_rate}"
