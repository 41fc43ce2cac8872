# Canard-controlled missile: four planar canards near the nose and four planar tail fins, both
# sets in the "+" orientation. Lengths in millimetres (units: mm) to show unit conversion; flow
# given as wind-tunnel conditions (unit Reynolds number and temperature) with a cold wall.
# Dimensions are representative of a canard missile of 12 calibres, not a particular design.
name: Canard missile, planar tail (wind-tunnel conditions)
units: mm
body:
  diameter: 80
  nose: {shape: von_karman, length: 240, bluntness_radius: 2}
  sections:
    - {shape: cylinder, length: 720}
fins:
  - name: canard
    count: 4
    type: planar
    root_chord: 60
    tip_chord: 20
    span: 45
    leading_edge_x: 300
    sweep_le_deg: 45
    section: {shape: modified_double_wedge, thickness: 3, flat_fraction: 0.5}
    roll_deg: 0
  - name: tail
    count: 4
    type: planar
    root_chord: 110
    tip_chord: 55
    span: 80
    leading_edge_x: 840
    tip_le_x: 895                # tip leading edge: sweep = atan(55 / 80) = 34.5 deg
    section: {shape: naca, digits: "0006"}
    roll_deg: 0
reference: {area: auto, length: auto, moment_point: [500, 0, 0]}
flow:
  mach: [0.6, 1.5, 2.0, 3.0]
  alpha_deg: [0, 2, 4, 6]
  beta_deg: [0, 2]
  reynolds_per_length: 1.5e7     # 1/m (always per metre), with the static temperature:
  temperature: 200               # K
  wall_temperature: 290          # K, an isothermal (model at room temperature) wall
  transition: turbulent
mesh: {body_rings: 80, panels_per_ring: 32, fin_strips: 6, fin_chordwise: 8}
coupling: {mode: transpiration, max_iterations: 20, tolerance: 1.0e-3, relaxation: 0.7}
output: {dir: results_canard, format: vtk}
transonic: {lower: 0.85, upper: 1.25}
