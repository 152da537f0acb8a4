tags: {1: owner, 2: stranger, 3: toy, 10: dog}
min_confidence: 0.5
