args:
  seed: {default: "1", description: "random seed"}
  clock: lockstep
  out:
components:
  - {name: a, binary: x, args: ["${clock}"], params: {seed: "${seed}", out: "${out}"}}
