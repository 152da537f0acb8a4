components:
  - {name: a, binary: x}
labs:
  one: {address: 10.0.0.256, role: [arena, nope], components: [a, a, b]}
  "two/../x": {address: 10.0.0.1, interface: "a very long interface name", components: []}
security: maybe
