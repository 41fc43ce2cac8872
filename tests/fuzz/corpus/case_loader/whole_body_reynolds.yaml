name: Sears-Haack body in a wind tunnel
units: ft
body: {shape: sears_haack, length: 2.0, diameter: 0.2}
reference: {area: auto, length: auto, moment_point: [1.0, 0, 0]}
flow:
  mach: [0.6, 1.0, 1.5]
  alpha_deg: [-2, 0, 4.5]
  beta_deg: [0, 1]
  reynolds_per_length: 1.2e7
  temperature: 220
  wall_temperature: 300
  transition: {x: 0.25}
mesh: {body_rings: 40, panels_per_ring: 16, segment_panels_per_ring: [0], spacing: geometric, growth: 1.1}
coupling: {mode: transpiration, max_iterations: 5, tolerance: 1e-4, relaxation: 0.7}
output: {dir: out/../results, format: vtk, vtk: false}
transonic: {lower: 0.85, upper: 1.25, fill: interpolate}
