# broken: altitude and unit Reynolds number both given
body:
  diameter: 0.1
  nose: {shape: cone, length: 0.3}
flow:
  mach: [2.0]
  altitude: 1000
  reynolds_per_length: 1.0e7
  temperature: 220
