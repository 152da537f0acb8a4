launch: 7
dds_config: "SSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSrue, reqоооооооооооооооооооооооооооооооооо: {q: 1}}, restart: gn-failure, max_restarts: 1, wait: t                                      rue, required: false, clock: lockstep}
  - {name: b, executable: y}
main: n/a
