grace_period: nan
startup_timeout: 1e300
domain: 233
components:
  - name: pong
    binary: ethoarena-pong
    max_restarts: -1
