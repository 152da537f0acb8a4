components:
  - name: pong
    binary: ethoarena-pong
    params: &p {a: *p}
