# Tangent ogive-cylinder with four planar tail fins: the case-file example of docs/case-file.md.
# A 10-calibre body (3-calibre tangent-ogive nose, cylinder, short conical boattail) with four
# swept, double-wedge tail fins. Run: aerocouple geometry examples/ogive_cylinder.yaml
name: Tangent ogive-cylinder with four fins
units: m                         # m (default) | mm | in | ft
body:
  diameter: 0.1
  nose: {shape: tangent_ogive, length: 0.3, bluntness_radius: 0.0}
  sections:
    - {shape: cylinder, length: 0.65}
    - {shape: boattail, length: 0.05, end_diameter: 0.08}
fins:
  - name: tail
    count: 4
    type: planar                 # planar | wrap_around
    root_chord: 0.1
    tip_chord: 0.05
    span: 0.08                   # semi-span from the body surface
    leading_edge_x: 0.88         # root leading edge, from the nose tip
    sweep_le_deg: 30
    section: {shape: double_wedge, thickness: 0.004}
    roll_deg: 0                  # 0: fins in the vertical and horizontal planes; 45: x
    cant_deg: 0
reference: {area: auto, length: auto, moment_point: [0.5, 0, 0]}
flow:
  mach: [0.5, 0.8, 1.5, 2.0]
  alpha_deg: [0, 2, 4]
  beta_deg: [0]
  altitude: 0                    # m, US Standard Atmosphere 1976; or reynolds_per_length + temperature
  wall: adiabatic                # or wall_temperature: 300
  transition: {x: 0.05}          # or free | laminar | turbulent
mesh: {body_rings: 60, panels_per_ring: 24, fin_strips: 8, fin_chordwise: 10}
coupling: {mode: displacement, max_iterations: 10, tolerance: 1.0e-3}
output: {dir: results}
