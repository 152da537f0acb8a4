pairs:
  - {vision: [0, 0], room: [6, 0]}
  - {vision: [1, 0], room: [6, 1]}
  - {vision: [0, 1], room: [5, 0]}
max_residual: 0.02
