# A body of revolution given by (x, r) stations, as read off a drawing: an ogive-cylinder with a
# short boattail, with three tail fins at 60 deg roll. The stations form one smooth interpolated
# profile (monotone piecewise cubic) from the nose tip [0, 0] to the base; `aerocouple fit` fits a
# shape-preserving profile to noisy stations instead.
name: Body given by stations, three tail fins
units: in
body:
  stations:
    - [0.0, 0.0]
    - [1.0, 0.45]
    - [2.0, 0.80]
    - [3.0, 1.05]
    - [4.0, 1.20]
    - [5.0, 1.25]
    - [14.0, 1.25]
    - [15.0, 1.15]
fins:
  - name: tail
    count: 3
    type: planar
    root_chord: 2.0
    tip_chord: 1.0
    span: 2.0
    leading_edge_x: 11.8
    sweep_le_deg: 35
    section: {shape: flat_plate, thickness: 0.08}
    roll_deg: 60
reference: {area: auto, length: auto}
flow:
  mach: [0.7, 2.0]
  alpha_deg: [0, 3]
  altitude: 3000
  transition: {x: 1.5}
mesh: {body_rings: 50, panels_per_ring: 24, fin_strips: 6, fin_chordwise: 8}
coupling: {mode: pressure}
