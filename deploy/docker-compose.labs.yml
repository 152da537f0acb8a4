# The distributed Strange Situation Test split over three labs (docs/labs.md) as containers: one
# container per lab, each running `ethoarena launch deploy/launch/sst-labs.yaml --lab NAME`, i.e.
# only that lab's components, on the Cyclone configuration the labs section gives it (unicast peers
# at the other labs' addresses, no multicast, DDS Security with the lab's own certificate).
#
# Networks: each lab has its own (its components and whatever else the lab runs: a console, a
# recorder); the three labs meet on `wan`, a stand-in for the wide-area network, at fixed
# addresses (10.78.0.1 arena, .2 brain, .3 devices — the addresses of the labs section).
#
#   ethoarena security init --out deploy/security                     # once, by the admin
#   ethoarena security add-lab arena --dir deploy/security --role arena,observer
#   ethoarena security add-lab brain --dir deploy/security --role brain
#   ethoarena security add-lab devices --dir deploy/security --role device
#   docker compose -f deploy/docker-compose.labs.yml up --build --abort-on-container-exit \
#     --exit-code-from arena                # docker-compose (v1) takes the same arguments
#
# Knobs (environment of `docker compose`): ETHOARENA_DOMAIN (default 0), ETHOARENA_SEED (1),
# ETHOARENA_CLOCK (lockstep or realtime), ETHOARENA_OUT (host directory, ../out),
# ETHOARENA_SECURITY (host path of the security directory, ./security), ETHOARENA_SCENARIO (path
# in the image). Validated by CTest `labs.DockerComposeLabsConfig` (`docker-compose config -q`).
# On real sites, each lab runs its own line of this file on its own host (docs/labs.md).

x-lab: &lab
  image: ethoarena:latest
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  volumes:
    - "${ETHOARENA_SECURITY:-./security}:/etc/ethoarena/security:ro"
    - "${ETHOARENA_OUT:-../out}:/out"
  stop_grace_period: 5s
  restart: "no"

x-launch: &launch
  - ethoarena
  - launch
  - /opt/ethoarena/deploy/launch/sst-labs.yaml
  - --domain
  - "${ETHOARENA_DOMAIN:-0}"
  - --set
  - "seed=${ETHOARENA_SEED:-1}"
  - --set
  - "clock=${ETHOARENA_CLOCK:-lockstep}"
  - --set
  - "sync=${ETHOARENA_CLOCK:-lockstep}"
  - --set
  - "scenario=${ETHOARENA_SCENARIO:-/opt/ethoarena/scenes/sst/short.scenario}"
  - --set
  - profile=/opt/ethoarena/scenes/sst/profiles/typical.profile
  - --set
  - model=/opt/ethoarena/scenes/sst/dog.model
  - --set
  - out=/out/sst-labs
  - --set
  - frames_out=
  - --set
  - frame_rate=0
  - --set
  - arena_address=10.78.0.1
  - --set
  - brain_address=10.78.0.2
  - --set
  - devices_address=10.78.0.3
  - --set
  - security_dir=/etc/ethoarena/security

services:
  arena:
    <<: *lab
    command: [--lab, arena]
    entrypoint: *launch
    networks:
      arena: {}
      wan: {ipv4_address: 10.78.0.1}
  brain:
    <<: *lab
    command: [--lab, brain]
    entrypoint: *launch
    networks:
      brain: {}
      wan: {ipv4_address: 10.78.0.2}
  devices:
    <<: *lab
    command: [--lab, devices]
    entrypoint: *launch
    networks:
      devices: {}
      wan: {ipv4_address: 10.78.0.3}

networks:
  arena: {internal: true}
  brain: {internal: true}
  devices: {internal: true}
  wan:
    ipam:
      config:
        - subnet: 10.78.0.0/24
