rotation_deg: 90
translation: [6.0, 0.0]
scale: 1.0
