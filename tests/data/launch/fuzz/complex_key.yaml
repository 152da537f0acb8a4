components:
  - name: pong
    binary: ethoarena-pong
    params:
      ? [a, b]
      : 1
