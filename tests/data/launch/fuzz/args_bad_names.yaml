args:
  9: 1
  "a b": {default: [1], description: {x: 1}}
  c: {default: ~, colour: 1}
components:
  - {name: a, binary: x}
