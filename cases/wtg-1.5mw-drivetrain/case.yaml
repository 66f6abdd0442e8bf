# The wtg-1.5mw gearbox (cases/wtg-1.5mw, a documented SUBSTITUTE for the seed paper's 1.5 MW
# gearbox) in its drivetrain: rotor on a flexible main shaft, FE shafts with bearings where they
# are, the housing as a superelement, the high-speed line with brake disc, coupling and
# generator, and gravity for the static state. Gear data are the default case's, unchanged.
# Drivetrain values: NREL 5 MW reference drivetrain (shared/data/bearings-nrel5mw.md, Nejad et
# al. 2016, doi 10.1002/we.1884) scaled to 880 kN m with the similarity laws of
# shared/data/README.md: tau = T_1.5 / T_5 = 880e3 / 3.946e6 = 0.2230 (5 MW at 12.1 rpm);
# lengths tau^(1/3) = 0.6065, masses tau, inertias tau^(5/3) = 0.0821, stiffnesses tau^(1/3)
# (torsional tau). Tags as in cases/wtg-1.5mw: [NREL5MW scaled], [wtg] default case value,
# [assumed] engineering choice (README.md). All values SI; z along the shafts, y up.
name: wtg-1.5mw-drivetrain
description: >-
  wtg-1.5mw gearbox in its drivetrain (SUBSTITUTE data): rotor on a flexible main shaft, FE
  shafts with bearings at their positions, a Craig-Bampton housing superelement
  (meshes/housing/wtg-1.5mw), HSS brake disc, coupling and generator, gravity.

model:
  dof_set: full                   # shafts bend: x, y, z and three rotations per body

bodies:
  - name: rotor
    mass: 24530                   # [NREL5MW scaled] 110 t x tau
    inertia: 4.696e6              # [NREL5MW scaled] 5.72e7 kg m^2 x tau^(5/3)
    transverse_inertia: 2.348e6   # [assumed] half the polar inertia (three blades + hub)
  - name: carrier
    mass: 3193                    # [wtg]
    inertia: 610.5                # [wtg]
  - name: ring
    fixed: true                   # [wtg] ring fixed to the housing
    position_error: {x: 50.0e-6}  # [wtg]
  - name: sun
    bore_diameter: 0.0            # [wtg]; mass, inertias derived from the teeth
  - name: h1
    bore_diameter: 0.34878        # [wtg]
  - name: h2
    bore_diameter: 0.0
  - name: h3
    bore_diameter: 0.20927
  - name: h4
    bore_diameter: 0.0
  - name: generator
    mass: 1500                    # [assumed] generator rotor (it sits on its own bearings)
    inertia: 43.85                # [NREL5MW scaled] 534.1 kg m^2 x tau^(5/3)
    transverse_inertia: 60.0      # [assumed]

planetary_stages:
  - name: ps
    sun: sun
    ring: ring
    carrier: carrier
    teeth: {sun: 21, planet: 39, ring: 99}   # [GRC] kept
    normal_module: 0.013951                  # [scaled] 10 mm x lambda
    normal_pressure_angle_deg: 20            # [GRC]
    helix_angle_deg: 7.5                     # [GRC]
    face_width: 0.31739                      # [scaled] 227.5 mm x lambda
    sun_hand: left                           # [GRC case, assumed]
    planets:
      count: 3                               # [paper] three planets, equally spaced
      bore_diameter: 0.41854                 # [scaled] 0.30 m x lambda; mass, inertia [derived]
      position_errors:                       # [assumed] planet pin position error on planet 1:
        - {tangential: 50.0e-6}              #   50 um tangential (the paper studies position
        - {}                                 #   errors but its values carry no units)
        - {}
    sun_planet:
      damping_ratio: 0.05                    # [assumed] 5 %
      stiffness_variation: {type: contact-ratio}  # [derived] contact-line length (eps_alpha,
                                             #   eps_beta), doc/theory.md; the paper's 7-term
                                             #   Fourier coefficients are not available
      error_amplitude: 5.0e-6                # [assumed] transmission error e_a at mesh frequency,
                                             #   5 um (the paper gives no value)
    ring_planet:                             # as the sun-planet meshes
      damping_ratio: 0.05
      stiffness_variation: {type: contact-ratio}
      error_amplitude: 5.0e-6
    planet_bearing:
      radial: 3.64e9                         # [scaled] GRC 2.61e9 x lambda
      axial: 1.40e8                          # [scaled] GRC 1.0e8 x lambda
      damping: {radial: 3.8e4, axial: 7.4e3}  # [assumed] 2 % of critical: 2 (0.02) sqrt(k m_planet)

meshes:
  - name: h1-h2
    gears: [h1, h2]
    teeth: [82, 23]                          # [GRC] kept
    normal_module: 0.011510                  # [scaled] 8.25 mm x lambda
    normal_pressure_angle_deg: 20            # [GRC]
    helix_angle_deg: 14                      # [GRC]
    face_width: 0.26507                      # [scaled] GRC case 190 mm x lambda
    hand: left                               # [GRC case, assumed]
    position_angle_deg: 0                    # [assumed] line of centres H1 -> H2
    damping_ratio: 0.05                      # [assumed]
    stiffness_variation: {type: contact-ratio}  # [derived]
    error_amplitude: 5.0e-6                  # [assumed] as the planet meshes
  - name: h3-h4
    gears: [h3, h4]
    teeth: [88, 22]                          # [GRC] kept
    normal_module: 0.0069756                 # [scaled] 5 mm x lambda
    normal_pressure_angle_deg: 20            # [GRC]
    helix_angle_deg: 14                      # [GRC]
    face_width: 0.19532                      # [scaled] GRC case 140 mm x lambda
    hand: right                              # [GRC case, assumed]
    position_angle_deg: 0                    # [paper/assumed] HSS position angle (H3 -> H4 line of
                                             #   centres); the paper sweeps -20..340 deg
    damping_ratio: 0.05                      # [assumed]
    stiffness_variation: {type: contact-ratio}  # [derived]
    error_amplitude: 5.0e-6                  # [assumed] as the planet meshes

shafts:
  - name: main                               # rotor to carrier: hollow forged shaft
    outer_diameter: 0.52                     # [assumed] with inner 0.26 m: G J / L = 1.93e8
    inner_diameter: 0.26                     #   N m/rad, the NREL 5 MW 8.676e8 x tau [NREL5MW
    stations:                                #   scaled]
      - {at: -2.80, body: rotor}
      - {at: 0.00, body: carrier}
  - name: lss                                # floating sun's quill, then H1's shaft
    stations:
      - {at: 0.00, body: sun}
      - {at: 1.35, body: h1}
      - {at: 1.90, name: lss-end}
    sections:
      - {to: 0.80, outer_diameter: 0.20927}  # [wtg] the default case's sun shaft
      - {to: 1.90, outer_diameter: 0.34878}  # [assumed] H1's bore
  - name: iss                                # H2 (pinion) and H3 (wheel)
    outer_diameter: 0.30                     # [assumed] the 1.1 m span between the housing
    max_element_length: 0.1572               #   walls needs more than the default case's 0.237
                                             #   m (H2-H3 shaft deflection 0.6 -> 0.2 mm)
    stations:
      - {at: 0.80, name: iss-start}
      - {at: 1.35, body: h2}
      - {at: 1.65, body: h3}
      - {at: 1.90, name: iss-end}
  - name: hss                                # H4 (pinion), brake disc, coupling hub
    outer_diameter: 0.20                     # [assumed] over the 1.1 m span (GRC HSS 0.10 m
    max_element_length: 0.12                 #   x 1.395 = 0.14 m sags 0.7 mm at H4)
    stations:
      - {at: 0.80, name: hss-start}
      - {at: 1.65, body: h4}
      - {at: 2.25, name: brake-disc, mass: 180, inertia: 9.0, transverse_inertia: 4.5}
                                             # [assumed] 0.8 m x 45 mm steel disc
      - {at: 2.45, name: coupling-hub, mass: 40, inertia: 0.6, transverse_inertia: 0.3}
  - name: coupling                           # HSS coupling to the generator: torsion and
    bodies: [coupling-hub, generator]        #   damping (the generator on its bearings)
    torsion: 1.5e6                           # [assumed] N m/rad: generator on coupling 29 Hz
    radial: 2.0e7                            # [assumed] flexible disc coupling
    axial: 1.0e7
    tilt: 2.0e5
    damping: {torsion: 325, radial: 2.0e3}   # [assumed] 2 % of critical on the generator

bearings:                                    # at their axial positions; each bearing of a
  # shaft's pair gets the default case's radial stiffness at the gear (the lumped bearing
  # stands for the pair), axial on the rear (locating) bearing; damping 2 % of critical
  # [assumed] as in the default case
  - {name: main-a, shaft: main, at: -2.30, radial: 9.10e9, tilt: 3.03e6,
     damping: {radial: 1.9e5}}               # [NREL5MW scaled] INP-A CARB x tau^(1/3)
  - {name: main-b, shaft: main, at: -1.10, radial: 9.34e9, axial: 2.46e8,
     damping: {radial: 1.9e5, axial: 3.5e4}} # [NREL5MW scaled] INP-B SRB
  - {name: carrier-bearing, shaft: main, at: -0.25, radial: 1.33e9, axial: 4.00e7,
     damping: {radial: 8.2e4, axial: 1.4e4}} # [wtg]
  - {name: lss-a, shaft: lss, at: 0.80, radial: 1.23e9, damping: {radial: 5.2e4}}
  - {name: lss-b, shaft: lss, at: 1.90, radial: 1.23e9, axial: 5.52e7,
     damping: {radial: 5.2e4, axial: 1.1e4}} # [wtg] h1-bearing
  - {name: iss-a, shaft: iss, at: 0.80, radial: 1.23e9, damping: {radial: 2.9e4}}
  - {name: iss-b, shaft: iss, at: 1.90, radial: 1.23e9, axial: 9.20e7,
     damping: {radial: 2.9e4, axial: 8.6e3}} # [wtg] h3-bearing (h2's 6.21e8 is softer)
  - {name: hss-a, shaft: hss, at: 0.80, radial: 6.21e8, damping: {radial: 5.5e3}}
  - {name: hss-b, shaft: hss, at: 1.90, radial: 6.21e8, axial: 1.67e8,
     damping: {radial: 5.5e3, axial: 2.8e3}} # [wtg] h4-bearing
  - {name: generator-bearings, body: generator, radial: 1.0e9, axial: 1.0e8, tilt: 2.0e7,
     damping: {radial: 2.4e4, axial: 7.7e3, tilt: 1.4e3}}   # [assumed]

housing:                                     # Craig-Bampton superelement of a box housing
  stiffness: ../../meshes/housing/wtg-1.5mw/stiffness.mtx   # (meshes/make_housing.py; its
  mass: ../../meshes/housing/wtg-1.5mw/mass.mtx             #   seats are the bearings above
  interface: ../../meshes/housing/wtg-1.5mw/interface.txt   #   but main-a/b: bedplate)
  rayleigh_beta: 1.0e-5                      # [assumed] ~1 % damping at 150 Hz

loads:
  input: {body: rotor, torque: 880.0e3, speed_rpm: 16.3}   # [paper] rated input torque
  output: {body: generator}
  gravity: {y: -9.81}                        # y up; shaft tilt left out [assumed]

analyses:
  static: {revolution_steps: 72}
  modal: {method: dense}
  transient:
    duration: 1.0
    skip: 0.3
    output_stride: 4
