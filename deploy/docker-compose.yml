# The distributed Strange Situation Test as containers: one service per component of
# deploy/launch/sst.yaml, same binaries, names, arguments and parameters (tests/integration/launch/
# compose_test.cpp keeps the two in step). The containers share a user-defined bridge network; Cyclone
# DDS (deploy/cyclonedds/lan.xml, mounted) discovers by multicast on each container's eth0, and
# nothing leaves that network.
#
#   docker compose -f deploy/docker-compose.yml up --build --abort-on-container-exit \
#     --exit-code-from observer                  # docker-compose (v1) takes the same arguments
#
# The report lands in out/sst of the repository, as with deploy/run.sh (the observer commits it as a
# whole before it acknowledges the last tick, so stopping everything when the first container exits
# is safe in lock-step), the PNG frames in out/sst-frames. Knobs (environment of `docker compose`):
#   ETHOARENA_DOMAIN   DDS domain id (default 0)          ETHOARENA_SEED   seed (default 1)
#   ETHOARENA_CLOCK    lockstep (default) or realtime     ETHOARENA_OUT    host directory (../out)
#   CYCLONEDDS_CONFIG  host path of the Cyclone config mounted as the containers' CYCLONEDDS_URI
#   ETHOARENA_CONSOLE_TOKENS, ETHOARENA_CONSOLE_PORT   the optional console (`--profile console`)
#   ETHOARENA_SCENARIO, ETHOARENA_PROFILE, ETHOARENA_MODEL, ETHOARENA_ROOM   paths inside the image (scenes/ is in
#                      /opt/ethoarena/scenes; mount your own next to /out to use other files)
# In real time the arena exits before the observer has written its report: run `up -d`, wait for the
# observer to exit (`docker compose wait observer`), then `down`.

x-component: &component
  image: ethoarena:latest
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  environment:
    ETHOARENA_DOMAIN: "${ETHOARENA_DOMAIN:-0}"
    CYCLONEDDS_URI: file:///etc/ethoarena/cyclonedds.xml
    ETHOARENA_IFACE: eth0
  volumes:
    - "${CYCLONEDDS_CONFIG:-./cyclonedds/lan.xml}:/etc/ethoarena/cyclonedds.xml:ro"
    - "${ETHOARENA_OUT:-../out}:/out"
  networks: [sst]
  stop_grace_period: 3s
  restart: "no"

services:
  dog_brain:
    <<: *component
    command:
      - ethoarena-dog-brain
      - --name
      - dog_brain
      - --clock
      - "${ETHOARENA_CLOCK:-lockstep}"
      - --param
      - "seed=${ETHOARENA_SEED:-1}"
      - --param
      - "profile=${ETHOARENA_PROFILE:-/opt/ethoarena/scenes/sst/profiles/typical.profile}"
      - --param
      - "model=${ETHOARENA_MODEL:-/opt/ethoarena/scenes/sst/dog.model}"
      - --param
      - "room=${ETHOARENA_ROOM:-/opt/ethoarena/scenes/sst/room.scene}"
  owner:
    <<: *component
    command:
      - ethoarena-cyberdevice
      - --name
      - owner
      - --role
      - owner
      - --id
      - owner
      - --clock
      - "${ETHOARENA_CLOCK:-lockstep}"
      - --param
      - "scenario=${ETHOARENA_SCENARIO:-/opt/ethoarena/scenes/sst/standard.scenario}"
      - --param
      - "room=${ETHOARENA_ROOM:-/opt/ethoarena/scenes/sst/room.scene}"
  stranger:
    <<: *component
    command:
      - ethoarena-cyberdevice
      - --name
      - stranger
      - --role
      - stranger
      - --id
      - stranger
      - --clock
      - "${ETHOARENA_CLOCK:-lockstep}"
      - --param
      - "scenario=${ETHOARENA_SCENARIO:-/opt/ethoarena/scenes/sst/standard.scenario}"
      - --param
      - "room=${ETHOARENA_ROOM:-/opt/ethoarena/scenes/sst/room.scene}"
  toy:
    <<: *component
    command: [ethoarena-cyberdevice, --name, toy, --role, toy, --id, toy]
  observer:
    <<: *component
    command:
      - ethoarena-observer
      - --name
      - observer
      - --clock
      - "${ETHOARENA_CLOCK:-lockstep}"
      - --param
      - "seed=${ETHOARENA_SEED:-1}"
      - --param
      - "scenario=${ETHOARENA_SCENARIO:-/opt/ethoarena/scenes/sst/standard.scenario}"
      - --param
      - "model=${ETHOARENA_MODEL:-/opt/ethoarena/scenes/sst/dog.model}"
      - --param
      - "room=${ETHOARENA_ROOM:-/opt/ethoarena/scenes/sst/room.scene}"
      - --param
      - out=/out/sst
  arena:
    <<: *component
    command:
      - ethoarena-arena
      - --name
      - arena
      - --param
      - "seed=${ETHOARENA_SEED:-1}"
      - --param
      - "scenario=${ETHOARENA_SCENARIO:-/opt/ethoarena/scenes/sst/standard.scenario}"
      - --param
      - "room=${ETHOARENA_ROOM:-/opt/ethoarena/scenes/sst/room.scene}"
      - --param
      - "sync=${ETHOARENA_CLOCK:-lockstep}"
      - --param
      - frames_out=/out/sst-frames
      - --param
      - frame_rate=1
  # The operator console (docs/console.md), only with `--profile console`; outside a container's
  # loopback it needs a token file: ETHOARENA_CONSOLE_TOKENS (a path inside the container, e.g. a
  # file mounted next to /out). Port 8080 of the host.
  console:
    <<: *component
    profiles: [console]
    ports: ["${ETHOARENA_CONSOLE_PORT:-8080}:8080"]
    command:
      - ethoarena-console
      - --name
      - console
      - --param
      - listen=0.0.0.0:8080
      - --param
      - "tokens=${ETHOARENA_CONSOLE_TOKENS:-/out/console.tokens}"

networks:
  sst:
    driver: bridge
